% blocks.lp with its atoms named hh/3 and oo/3 and shown as the terms h(…) and o(…): compare
% counts histories on the atoms h/3, o/3, r/2, which this encoding has none of, so it counted
% one model against blocks.cp's 37 at length 6 and called them "decided", not equivalent.

#program base.
block(a;b;c;d).
location(table). location(B) :- block(B).
hh(loc(a),table,0). hh(loc(b),a,0). hh(loc(c),b,0). hh(loc(d),c,0).
#show h(C,V,T) : hh(C,V,T). #show o(A,V,T) : oo(A,V,T).

#program step(t).
% at most one move per step (noconcurrency), never onto itself
{ oo(move(B,L),true,t-1) : block(B), location(L), B != L } 1.
moved(B,t) :- oo(move(B,_),true,t-1).
hh(loc(B),L,t) :- oo(move(B,L),true,t-1).
hh(loc(B),L,t) :- hh(loc(B),L,t-1), not moved(B,t).
% the moved block is clear, the target block is clear, and the block really moves
:- oo(move(B,_),true,t-1), hh(loc(_),B,t-1).
:- oo(move(_,B1),true,t-1), block(B1), hh(loc(_),B1,t-1).
:- oo(move(B,L),true,t-1), hh(loc(B),L,t-1).

#program check(t).
#external query(t).
:- query(t), not hh(loc(d),table,t).
:- query(t), not hh(loc(c),d,t).
:- query(t), not hh(loc(b),c,t).
:- query(t), not hh(loc(a),b,t).
