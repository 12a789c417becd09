% blocks.lp whose step(t) part also defines a state atom of step t+1, outside causeway's
% interface: the next step's part defines it again (clingo: redefinition of atom), an input
% error of this file (for compare).

#program base.
block(a;b;c;d).
location(table). location(B) :- block(B).
h(loc(a),table,0). h(loc(b),a,0). h(loc(c),b,0). h(loc(d),c,0).
#show h/3. #show o/3.

#program step(t).
% at most one move per step (noconcurrency), never onto itself
{ o(move(B,L),true,t-1) : block(B), location(L), B != L } 1.
{ h(loc(B),table,t+1) } :- block(B), t > 0.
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
