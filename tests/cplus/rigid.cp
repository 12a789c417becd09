% Rigid constants, declared explicitly and by a bare sort, are free once and keep their value.
% (Regression test: the translation once gave them no choice, so every description with a
% rigid constant that no law causes was unsatisfiable.)
%
% Derivation: home has 2 values, size 3, chosen once for the whole history; nothing else.
%   query 0: length 1: 2 * 3 = 6.   query 1: home=a at 0 and size=2 at the end: 1.
%   query 2: size differs between 0 and 1: impossible for a rigid constant: none.
% Cross-check: crosscheck/rigid.py.
%
% expect: query 0: SATISFIABLE maxstep 1 models 6
% expect: query 1: SATISFIABLE maxstep 1 models 1
% expect: query 2: UNSATISFIABLE

:- sorts place.
:- objects a, b :: place.
:- constants
  home :: rigid(place);
  size :: 0..2.

:- query label :: 0; maxstep :: 1.
:- query label :: 1; maxstep :: 1; 0: home=a; maxstep: size=2.
:- query label :: 2; maxstep :: 1; (0: size) \= (1: size).
