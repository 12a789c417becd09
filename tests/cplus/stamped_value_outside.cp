% `c \= (k: c)` with k past the history is false, as `(0: c) \= (k: c)` is: the term stamped k
% has no value there, so there are no two values to differ. Its negation `-(0: c = (k: c))`
% holds. (`0: c \= (4: c)` was read as the negation of `0: c = (4: c)` and held vacuously at
% every length below 4.)
%
% Derivation: c in 0..2 is free at 0; a causes c=2, otherwise c stays. Each step: a or not.
%   query 0: length 1, (4: c) outside: false: no model.
%   query 1: the same written with two stamped terms: no model.
%   query 2: length 1, the negation of a false formula holds: 3 * 2 = 6 models.
%   query 3: 1..4: false below length 4; at 4, c0 differs from c4 when c0 is 0 or 1 and a
%            happens at least once: 2 * (2^4 - 1) = 30 models.
%
% expect: query 0: UNSATISFIABLE
% expect: query 1: UNSATISFIABLE
% expect: query 2: SATISFIABLE maxstep 1 models 6
% expect: query 3: SATISFIABLE maxstep 4 models 30

:- sorts n.
:- objects 0..2 :: n.
:- constants c :: inertialFluent(n); a :: exogenousAction.

a causes c=2.

:- query label :: 0; maxstep :: 1; 0: c \= (4: c).
:- query label :: 1; maxstep :: 1; (0: c) \= (4: c).
:- query label :: 2; maxstep :: 1; -(0: c = (4: c)).
:- query label :: 3; maxstep :: 1..4; 0: c \= (4: c).
