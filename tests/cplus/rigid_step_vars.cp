% A query formula about rigid constants with a variable over `step` is true or false with the
% horizon, so its auxiliary atom is defined at every length, not once in the base part, where
% `step` has the one member 0. (`[\/T | k = T & T > 1]` had no model at any length.)
%
% Derivation: k in 0..2 is chosen once (exogenous); a or not at each step.
%   query 0: length 2, k = T for a step T > 1: k = 2, a free at 2 steps: 4 models.
%   query 1: length 2, k differs from every step 0..2: no k does: no model.
%   query 2: 0..2, k = T for a step T > 0: none at length 0; at length 1 k = 1, a free:
%            2 models.
%
% expect: query 0: SATISFIABLE maxstep 2 models 4
% expect: query 1: UNSATISFIABLE
% expect: query 2: SATISFIABLE maxstep 1 models 2

:- sorts n.
:- objects 0..2 :: n.
:- variables T :: step.
:- constants k :: rigid(n); a :: exogenousAction.

exogenous k.

:- query label :: 0; maxstep :: 2; [\/T | k = T & T > 1].
:- query label :: 1; maxstep :: 2; [/\T | k \= T].
:- query label :: 2; maxstep :: 0..2; [\/T | k = T & T > 0].
