% The check part of tests/data/include/blocks-main.lp, included by it.
#program check(t).
#external query(t).
:- query(t), not h(loc(d),table,t).
:- query(t), not h(loc(c),d,t).
:- query(t), not h(loc(b),c,t).
:- query(t), not h(loc(a),b,t).
