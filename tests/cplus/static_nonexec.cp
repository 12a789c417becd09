% Static nonexecutability: `nonexecutable` laws whose `where` decides alone which values of an
% exogenous action are ruled out (the translation drops those values from the action's choice),
% beside one law with two actions, which stays a constraint.
%
% Derivation: drop(2) and drop(4) never occur (even coins); drop(3) always occurs (its value
% false is ruled out); pay takes none, 1, 2 or 3 (0 and values above 3 ruled out); drop(C) with
% pay=1 is nonexecutable, so pay=1 never occurs (drop(3) always does). pay=A sets total to A;
% otherwise total is inertial. drop(1) is free at every step.
%   query 0: one step from total=0: pay in {none,2,3} times drop(1) free: 6.
%   query 1: total=6 needs pay=6: never, at any length 0..3.
%   query 2: total=4 needs pay=4, ruled out: never.
%   query 3: 0 -> 2 -> 3 in exactly two steps: pay=2 then pay=3, drop(1) free twice: 4.
%   query 4: 0 -> 1 needs pay=1 while drop(3) occurs: none.
% Cross-check: crosscheck/static_nonexec.py.
%
% expect: query 0: SATISFIABLE maxstep 1 models 6
% expect: query 1: UNSATISFIABLE
% expect: query 2: UNSATISFIABLE
% expect: query 3: SATISFIABLE maxstep 2 models 4
% expect: query 4: UNSATISFIABLE

:- sorts coin; amount.
:- objects 1..4 :: coin; 0..6 :: amount.
:- variables C :: coin; A :: amount.

:- constants
  drop(coin) :: exogenousAction;
  pay        :: exogenousAction(amount*);
  total      :: inertialFluent(amount).

nonexecutable drop(C) where C mod 2 = 0.
nonexecutable drop(C)=false where C = 3.
nonexecutable pay=A where A > 3.
nonexecutable pay=A where A = 0.
nonexecutable drop(C) & pay=A where A < 2.
pay=A causes total=A.

:- query label :: 0; maxstep :: 1; 0: total=0.
:- query label :: 1; maxstep :: 0..3; 0: total=0; maxstep: total=6.
:- query label :: 2; maxstep :: 0..3; 0: total=0; maxstep: total=4.
:- query label :: 3; maxstep :: 2; 0: total=0; 1: total=2; 2: total=3.
:- query label :: 4; maxstep :: 1; 0: total=0; 1: total=1.
