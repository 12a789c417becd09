% An item stamped 0 that compares with a stamped term `(k: n)` is about time k too: it is
% checked at every length, not in the base part, which is grounded once at horizon 0. (It was
% put in base, where every stamp k > 0 is past the history: `0: n = (2: n)` had no model at
% length 2 and `0: n \= (2: n)` held in every history.)
%
% Derivation: n in 0..2 is free at 0; up raises it by one and is not executable at 2; each
% step up or not. The histories of length 2 from n0 (steps: - none, u up):
%   n0=0: --, u-, -u, uu: n = 000, 011, 001, 012.   n0=1: --, u-, -u: 111, 122, 112.
%   n0=2: --: 222.  8 in all.
%   query 0: n0 = n2: the three without up: 3 models.
%   query 1: n0 differs from n2: the other five.
%   query 2: 1..2, n0 < n1: length 1 with up at 0, from n0 = 0 or 1: 2 models.
%   query 3: (3: n) is past a history of length 2, so the comparison is false: no model.
%
% expect: query 0: SATISFIABLE maxstep 2 models 3
% expect: query 1: SATISFIABLE maxstep 2 models 5
% expect: query 2: SATISFIABLE maxstep 1 models 2
% expect: query 3: UNSATISFIABLE

:- sorts level.
:- objects 0..2 :: level.
:- variables N :: level.
:- constants n :: inertialFluent(level); up :: exogenousAction.

up causes n=N+1 if n=N where N < 2.
nonexecutable up if n=2.

:- query label :: 0; maxstep :: 2; 0: n = (2: n).
:- query label :: 1; maxstep :: 2; 0: n \= (2: n).
:- query label :: 2; maxstep :: 1..2; 0: n < (1: n).
:- query label :: 3; maxstep :: 2; 0: n = (3: n).
