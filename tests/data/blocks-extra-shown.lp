% encodings/blocks.lp with an extra shown atom: compare must still count histories, not answer sets.
% Blocks world, hand-written in ASP with causeway's interface, the same domain and query as
% blocks.cp: `causeway compare encodings/blocks.cp encodings/blocks.lp` shows them equivalent.
% Interface: parts base / step(t) / check(t) with #external query(t); shown atoms
% h(c,v,t) (fluent c has value v at state t) and o(a,v,t) (action a has value v from t to t+1).

#program base.
block(a;b;c;d).
location(table). location(B) :- block(B).
h(loc(a),table,0). h(loc(b),a,0). h(loc(c),b,0). h(loc(d),c,0).
#show h/3. #show o/3.

#program step(t).
% at most one move per step (noconcurrency), never onto itself
{ o(move(B,L),true,t-1) : block(B), location(L), B != L } 1.
moved(B,t) :- o(move(B,_),true,t-1).
h(loc(B),L,t) :- o(move(B,L),true,t-1).
h(loc(B),L,t) :- h(loc(B),L,t-1), not moved(B,t).
% the moved block is clear, the target block is clear, and the block really moves
:- o(move(B,_),true,t-1), h(loc(_),B,t-1).
:- o(move(_,B1),true,t-1), block(B1), h(loc(_),B1,t-1).
:- o(move(B,L),true,t-1), h(loc(B),L,t-1).

#program check(t).
#external query(t).
:- query(t), not h(loc(d),table,t).
:- query(t), not h(loc(c),d,t).
:- query(t), not h(loc(b),c,t).
:- query(t), not h(loc(a),b,t).

% Not part of the domain: a shown atom outside the interface, free at every step.
#program step(t).
{ junk(t) }.
#show junk/1.
