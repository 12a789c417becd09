% blocks.lp with its check part in a file beside it, included by a relative name: clingo
% reads it beside this file, whatever the working directory (for compare).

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

% "#include" in a comment and a string are left alone.
name("#include \"nowhere.lp\".").
#include "blocks-goal.lp".
