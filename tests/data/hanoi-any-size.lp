% encodings/hanoi.lp without the rule that a disk goes only on a bigger one: plans get shorter.
% Towers of Hanoi, hand-written in ASP with causeway's interface (see blocks.lp): the same
% domain and query as hanoi.cp, which `causeway compare` shows equivalent.

#program base.
disk(1..3). peg(p1;p2;p3).
loc(X) :- disk(X). loc(X) :- peg(X).
h(on(3),p1,0). h(on(2),3,0). h(on(1),2,0).
#show h/3. #show o/3.

#program step(t).
{ o(move(D,L),true,t-1) : disk(D), loc(L) } 1.
moved(D,t) :- o(move(D,_),true,t-1).
h(on(D),L,t) :- o(move(D,L),true,t-1).
h(on(D),L,t) :- h(on(D),L,t-1), not moved(D,t).
:- o(move(D,_),true,t-1), h(on(_),D,t-1).
:- o(move(D,L),true,t-1), h(on(D1),L,t-1), D1 != D.
:- o(move(D,L),true,t-1), h(on(D),L,t-1).

#program check(t).
#external query(t).
:- query(t), not h(on(3),p3,t).
:- query(t), not h(on(2),3,t).
:- query(t), not h(on(1),2,t).
