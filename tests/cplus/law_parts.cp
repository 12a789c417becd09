% The `if`, `after` and `unless` parts of `always` and `rigid` laws. `always F after H` forbids
% transitions from H where F fails; `rigid c if G unless ab` forbids c to change into a state
% where G holds and ab does not. (All three parts were dropped: `always a after q` demanded a
% everywhere, and `rigid p if r` made p rigid everywhere.)
%
% Laws: a causes p, e causes -p, f causes r; always a after q; rigid p if r; rigid r unless
% ab1, with ab1 caused in states where p holds.
% Derivation, one step; q, r, p as the query fixes them at 0:
%   query 0: q and no a at 0: UNSATISFIABLE.
%   query 1: no q, no p, no r, a: p at 1; r stays false (f would make r at 1, where p
%            changed), e would conflict with a: 1 model.
%   query 2: as query 1 with f as well: r at 1 forbids p's change: UNSATISFIABLE.
%   query 3: no q, p, no r, f and neither a nor e: p stays, so ab1 at 1 lets r change: 1 model.
%   query 4: no q, no p, no r, f and neither a nor e: no ab1 at 1, r cannot change:
%            UNSATISFIABLE.
%
% expect: query 0: UNSATISFIABLE
% expect: query 1: SATISFIABLE maxstep 1 models 1
% expect: query 2: UNSATISFIABLE
% expect: query 3: SATISFIABLE maxstep 1 models 1
% expect: query 4: UNSATISFIABLE

:- constants p, q, r :: inertialFluent; a, e, f :: exogenousAction.

a causes p.
e causes -p.
f causes r.
always a after q.
rigid p if r.
rigid r unless ab1.
caused ab1 if p.

:- query label :: 0; maxstep :: 1; 0: q & -a.
:- query label :: 1; maxstep :: 1; 0: -q & -p & -r; 0: a.
:- query label :: 2; maxstep :: 1; 0: -q & -p & -r; 0: a & f.
:- query label :: 3; maxstep :: 1; 0: -q & p & -r; 0: f & -a & -e; 1: r.
:- query label :: 4; maxstep :: 1; 0: -q & -p & -r; 0: f & -a & -e.
