% Counter: an additive fluent changed by several actions with equal and different
% contributions, maxAdditive from a macro, and `where` with arithmetic (mod, abs, //).
%
% Derivation: level stays in 1..3 (impossible where abs(M-2)//2 = 1 excludes 0 and 4); take is
% nonexecutable at odd levels; the next level is the level plus the sum of the contributions
% put(1) +1, put(2) +2, bonus +1, take -1 (put(1) and bonus contribute equally and must both count).
%   query 0: 1 -> 3, take impossible at 1: {put(2)} or {put(1), bonus}: 2.
%   query 1: 2 -> 2: {}, {take, put(1)}, {take, bonus}: 3.
%   query 2: 2 -> 1 within 1..3: at length 1, {take} only: 1.
%   query 3: from 3 nothing can go down (take impossible at 3) or up (4 is impossible): none.
% Cross-check: crosscheck/counter.py (sum of contributions with #sum).
%
% expect: query 0: SATISFIABLE maxstep 1 models 2
% expect: query 1: SATISFIABLE maxstep 1 models 3
% expect: query 2: SATISFIABLE maxstep 1 models 1
% expect: query 3: UNSATISFIABLE

:- macros top -> 4.
:- maxAdditive :: top.

:- sorts amount; unit.
:- objects 0..top :: amount; 1..2 :: unit.
:- variables M :: amount; U :: unit.

:- constants
  level   :: additiveFluent(amount);
  put(unit) :: exogenousAction;
  bonus   :: exogenousAction;
  take    :: exogenousAction.

put(U) increments level by U.
bonus increments level by 1.
take decrements level by 1.
nonexecutable take if level=M where M mod 2 = 1.
impossible level=M where abs(M-2)//2 = 1.

:- query label :: 0; maxstep :: 1; 0: level=1; 1: level=3.
:- query label :: 1; maxstep :: 1; 0: level=2; 1: level=2.
:- query label :: 2; maxstep :: 1..3; 0: level=2; maxstep: level=1.
:- query label :: 3; maxstep :: 1..3; 0: level=3; maxstep: level=1.
