% An item stamped 0 with a variable over `step` or `astep`, quantified or schematic, is
% checked at every length, not in the base part: base is grounded at horizon 0, where `step`
% has the one member 0 and `astep` none. (`0: [\/T | c = T & T > 1]` had no model at length 2,
% and `0: [/\T | c \= T]` held whenever c was not 0.)
%
% Derivation: c in 0..2 is free at 0; a causes c=2, otherwise c stays; each step a or not.
% Histories of length 2: 3 * 4 = 12; of length 1: 3 * 2 = 6.
%   query 0: length 2, c0 = T for a step T > 1: c0 = 2: 4 models.
%   query 1: length 2, c0 differs from every step 0..2: no c0 does: no model.
%   query 2: length 2, c0 = A for an action step A in 0..1 with A > 0: c0 = 1: 4 models.
%   query 3: 0..2, c0 = T for a step T > 0: none at length 0 (step 0 only); at length 1
%            c0 = 1, a free: 2 models.
%   query 4: length 1, schematic T: c0 differs from steps 0 and 1: c0 = 2: 2 models.
%
% expect: query 0: SATISFIABLE maxstep 2 models 4
% expect: query 1: UNSATISFIABLE
% expect: query 2: SATISFIABLE maxstep 2 models 4
% expect: query 3: SATISFIABLE maxstep 1 models 2
% expect: query 4: SATISFIABLE maxstep 1 models 2

:- sorts n.
:- objects 0..2 :: n.
:- variables T :: step; A :: astep.
:- constants c :: inertialFluent(n); a :: exogenousAction.

a causes c=2.

:- query label :: 0; maxstep :: 2; 0: [\/T | c = T & T > 1].
:- query label :: 1; maxstep :: 2; 0: [/\T | c \= T].
:- query label :: 2; maxstep :: 2; 0: [\/A | c = A & A > 0].
:- query label :: 3; maxstep :: 0..2; 0: [\/T | c = T & T > 0].
:- query label :: 4; maxstep :: 1; 0: c \= T.
