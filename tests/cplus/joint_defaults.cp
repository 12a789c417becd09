% `default F` is `caused F if F`, and `A may cause F` is `caused F if F after A`: with F a
% conjunction each atom of F is caused only where all of F holds, so the atoms come true
% together or not at all. (Each atom was made a default of its own: `default p & q` let p
% hold without q.)
%
% Derivation:
%   query 0: length 0; p, q statically determined, false by default unless both hold (the
%            joint default): {p,q} or neither, times r, s free: 2 * 4 = 8 models.
%   query 1: length 1 from -r, -s with a: r and s inertial, a may cause both; b and d actions
%            false by default, a may cause both: (neither or both of r, s) x (neither or both
%            of b, d) x (p, q jointly or not, at 0 and at 1): 2 * 2 * 4 = 16 models.
%   query 2: as query 1 but r without s at 1: UNSATISFIABLE.
%
% expect: query 0: SATISFIABLE maxstep 0 models 8
% expect: query 1: SATISFIABLE maxstep 1 models 16
% expect: query 2: UNSATISFIABLE

:- constants
  p, q :: sdFluent;
  r, s :: inertialFluent;
  a :: exogenousAction;
  b, d :: action.

default p & q.
default -p.
default -q.
a may cause r & s.
a may cause b & d.
default -b.
default -d.

:- query label :: 0; maxstep :: 0.
:- query label :: 1; maxstep :: 1; 0: -r & -s & a.
:- query label :: 2; maxstep :: 1; 0: -r & -s & a; 1: r & -s.
