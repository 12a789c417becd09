% Tokens: formulas. Quantifiers, `->>`, `<->`, `++` (and `|`), `\=` between constants, `>` between
% constants, CCalc's `,` conjunction, term order and arithmetic in `where`, a value computed
% from a variable (K+1), `a..infinity`, `maxstep-1:` and stamped sub-formulas comparing one
% constant at two times.
%
% Derivation: two tokens on positions 0..3, never on the same one; step_right moves a token one
% position right (not from 3); at most one token moves per step.
%   query 0 (length 0): t1 on 2 or 3 and no token on 0: t1=2, t2 in {1,3}; t1=3, t2 in {1,2}: 4.
%   query 1: t1 in {0,2} (++); t1=0 forces t2=1 (->>), and t2=3 <-> t1=2 holds; t1=2 forces
%     t2=3: 2.
%   query far: from (0,1) to (2,3) needs 4 moves, t2 first: t2 t2 t1 t1 and t2 t1 t2 t1: 2.
%   query 3: t2 ends where it started (so never moves), t1 moves at transition 1 from 0 to 1
%     (from 1 it would hit t2 at 2), so nothing moves at transition 0: 1.
%   query 4: t2 is right of t1 at the end (constant-to-constant `>`), both on 0..3 at length 0:
%     the 6 ordered pairs with t2 > t1.
% Cross-check: crosscheck/tokens.py.
%
% expect: query 0: SATISFIABLE maxstep 0 models 4
% expect: query 1: SATISFIABLE maxstep 0 models 2
% expect: query far: SATISFIABLE maxstep 4 models 2
% expect: query 3: SATISFIABLE maxstep 2 models 1
% expect: query 4: SATISFIABLE maxstep 0 models 6
% expect: query 5: SATISFIABLE maxstep 0 models 2

:- sorts pos; token.
:- objects 0..3 :: pos; t1, t2 :: token.
:- variables K :: pos; X, Y :: token.

:- constants
  loc(token)        :: inertialFluent(pos);
  step_right(token) :: exogenousAction.

step_right(X) causes loc(X)=K+1 if loc(X)=K where K < 3.
nonexecutable step_right(X) if loc(X)=3.
impossible loc(X)=K & loc(Y)=K where X @< Y.
nonexecutable step_right(X), step_right(Y) where X @< Y.

:- query label :: 0; maxstep :: 0;
  0: [\/K | loc(t1)=K & K >= 2] & [/\X | loc(X)\=0].

:- query label :: 1; maxstep :: 0;
  0: (loc(t1)=0 ->> loc(t2)=1) & (loc(t2)=3 <-> loc(t1)=2) & (loc(t1)=0 ++ loc(t1)=2).

:- query label :: far; maxstep :: 1..infinity;
  0: loc(t1)=0 & loc(t2)=1;
  maxstep: loc(t1)=2 & loc(t2)=3.

:- query label :: 3; maxstep :: 2;
  0: loc(t1)=0 & loc(t2)=2;
  maxstep-1: step_right(t1);
  (0: loc(t2)) = (maxstep: loc(t2)).

:- query label :: 4; maxstep :: 0;
  0: loc(t2) > loc(t1).

% query 1 with Cplus2ASP v3's `|` for `++`: the same 2 models.
:- query label :: 5; maxstep :: 0;
  0: (loc(t1)=0 ->> loc(t2)=1) & (loc(t2)=3 <-> loc(t1)=2) & (loc(t1)=0 | loc(t1)=2).
