% `unless ab` in the laws about an action (`A causes B` and `caused B if A` with B an action,
% `A increments C`), and `after` in an increment law. The abnormality is an action beside the
% law's action, and the `after` part of an increment, like its `if` part, is about the state
% the action starts in. (`a causes b unless ab1` was rejected as "an action cannot be caused `after` a previous
% state"; the `unless` and the `after` of an increment law were dropped, so c grew anyway;
% the abnormality of `caused g if d unless ab3` was a fluent, which `caused ab3 if a` cannot
% cause.)
%
% Derivation, one step from c=0, -p and -s; q is inertial and free at 0 unless the query fixes
% it; e causes ab1 and ab2, a causes ab3:
%   query 0: a and e, no d: ab1 blocks b (so no p), ab2 blocks a's contribution (c stays 0);
%            q free: 2 models.
%   query 1: a, no e, no d: b, so p; c = 1; q free: 2 models.
%   query 2: d from -q, no a: d's law does not apply, c = 0, not 2: UNSATISFIABLE.
%   query 3: d from q, no a: c = 2; e free: 2 models.
%   query 4: a and d from q, no e: c = 1 + 2 = 3 and p: 1 model.
%   query 5: d from q, neither a nor e: c = 2, and g (caused by d) makes s: 1 model.
%   query 6: d with a: ab3 blocks g, so s stays false: UNSATISFIABLE.
%
% expect: query 0: SATISFIABLE maxstep 1 models 2
% expect: query 1: SATISFIABLE maxstep 1 models 2
% expect: query 2: UNSATISFIABLE
% expect: query 3: SATISFIABLE maxstep 1 models 2
% expect: query 4: SATISFIABLE maxstep 1 models 1
% expect: query 5: SATISFIABLE maxstep 1 models 1
% expect: query 6: UNSATISFIABLE

:- maxAdditive :: 3.
:- constants
  p, q, s :: inertialFluent;
  a, d, e :: exogenousAction;
  b, g :: action;
  c :: additiveFluent(0..3).

a causes b unless ab1.
default -b.
b causes p.
a increments c by 1 unless ab2.
d increments c by 2 after q.
caused ab1 if e.
caused ab2 if e.
caused g if d unless ab3.
default -g.
g causes s.
caused ab3 if a.

:- query label :: 0; maxstep :: 1; 0: c=0 & -p & -s; 0: a & e & -d.
:- query label :: 1; maxstep :: 1; 0: c=0 & -p & -s; 0: a & -e & -d; 1: p & c=1.
:- query label :: 2; maxstep :: 1; 0: c=0 & -p & -s & -q; 0: d & -a; 1: c=2.
:- query label :: 3; maxstep :: 1; 0: c=0 & -p & -s & q; 0: d & -a; 1: c=2.
:- query label :: 4; maxstep :: 1; 0: c=0 & -p & -s & q; 0: a & d & -e; 1: c=3 & p.
:- query label :: 5; maxstep :: 1; 0: c=0 & -p & q & -s; 0: d & -a & -e; 1: s.
:- query label :: 6; maxstep :: 1; 0: c=0 & -p & q & -s; 0: d & a & -e; 1: s.
