% A head value with unary minus applied to a constant inside more arithmetic:
% `-(e) mod 2` reads e into a variable D'n whose only positive occurrence is in the head's sort
% guard `sort(s3,((((-(D'n)\2)+2)\2)+2))`, from which gringo cannot bind it; the variable
% needs its own guard (the translation once took `-(D'n)` for a direct argument and left the
% rule unsafe, a grounding error in every encoding).
%
% d and e are statically determined and cause each other: in every state d = e = v with
% v = (-v mod 2) + 2. v = 0: 0+2 = 2, no; v = 1: 1+2 = 3, no; v = 2: 0+2 = 2, yes; v = 3:
% 1+2 = 3, yes. So 2 states, each on its own (no actions).
%   query 0: maxstep 0: 2 models.   query 1: maxstep 1: 2 * 2 = 4 (one action-free step).
%   query 2: d = 0 at 0: none.
%
% expect: query 0: SATISFIABLE maxstep 0 models 2
% expect: query 1: SATISFIABLE maxstep 1 models 4
% expect: query 2: UNSATISFIABLE

:- sorts s3.
:- objects 0..3 :: s3.
:- constants d, e :: sdFluent(s3).

caused e = d.
caused d = (-(e) mod 2) + 2.

:- query label :: 0; maxstep :: 0.
:- query label :: 1; maxstep :: 1.
:- query label :: 2; maxstep :: 0; 0: d = 0.
