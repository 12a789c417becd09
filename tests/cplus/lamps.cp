% Lamps: sort hierarchy with a group, a range with a macro bound, inertial fluents, exogenous
% actions, `causes`, a static fact on a member of the supersort, noconcurrency, query labels,
% exact and ranged maxstep, stamps 0:, k: and maxstep:.
%
% Derivation: on(p) is caused at every step, so it is true in every model. toggle(L) flips
% on(L); with noconcurrency at most one toggle per step.
%   query 0: both lamps off at 0 and on at 2 needs one toggle per step, distinct lamps: 2 orders.
%   query 1: the same in one step needs two toggles at once: none.
%   query reach: range 0..5; lengths 0 and 1 fail as above, length 2 has the 2 orders.
%   query 3: on(l1) at 1. If on(l1) at 0, the action is none or toggle(l2) (2) times on(l2) at 0
%     (2) = 4; else toggle(l1) (1) times on(l2) (2) = 2; 6 in all.
% Cross-check: crosscheck/lamps.py (next state = previous xor toggled).
%
% expect: query 0: SATISFIABLE maxstep 2 models 2
% expect: query 1: UNSATISFIABLE
% expect: query reach: SATISFIABLE maxstep 2 models 2
% expect: query 3: SATISFIABLE maxstep 1 models 6

:- macros n -> 1.

:- sorts thing >> (lamp; plug); num.

:- objects
  l1, l2 :: lamp;
  p      :: plug;
  0..n+1 :: num.

:- variables L :: lamp.

:- constants
  on(thing)  :: inertialFluent;
  toggle(lamp) :: exogenousAction.

toggle(L) causes on(L) if -on(L).
toggle(L) causes -on(L) if on(L).
caused on(p).
noconcurrency.

:- query label :: 0; maxstep :: 2;
  0: -on(l1) & -on(l2);
  maxstep: on(l1) & on(l2).

:- query label :: 1; maxstep :: 1;
  0: -on(l1) & -on(l2);
  maxstep: on(l1) & on(l2).

:- query label :: reach; maxstep :: 0..n+4;
  0: -on(l1) & -on(l2);
  maxstep: on(l1) & on(l2).

:- query label :: 3; maxstep :: 1;
  1: on(l1).
