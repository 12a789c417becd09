% Rigid constants, declared explicitly and by a bare sort, keep one value for the whole history.
% Like statically determined fluents they have no value unless a law causes one: here
% `exogenous` makes home and size free and `default -big` makes big false. (This is the
% reading of CCalc and Cplus2ASP: the zoo domain of ../shared defines its rigid constants by
% `default` laws, and its expected plan lengths need that; a free rigid gives shorter plans.)
%
% Derivation: home has 2 values, size 3, chosen once; big is false.
%   query 0: length 1: 2 * 3 = 6.   query 1: home=a at 0 and size=2 at the end: 1.
%   query 2: size differs between 0 and 1: impossible for a rigid constant: none.
%   query 3: big has no cause to be true: none.
% Cross-check: crosscheck/rigid.py.
%
% expect: query 0: SATISFIABLE maxstep 1 models 6
% expect: query 1: SATISFIABLE maxstep 1 models 1
% expect: query 2: UNSATISFIABLE
% expect: query 3: UNSATISFIABLE

:- sorts place.
:- objects a, b :: place.
:- constants
  home :: rigid(place);
  size :: 0..2;
  big  :: rigid.

exogenous home.
exogenous size.
default -big.

:- query label :: 0; maxstep :: 1.
:- query label :: 1; maxstep :: 1; 0: home=a; maxstep: size=2.
:- query label :: 2; maxstep :: 1; (0: size) \= (1: size).
:- query label :: 3; maxstep :: 0; 0: big.
