% `default F` is `caused F if F`, and `A may cause F` is `caused F if F after A`: with F a
% conjunction each atom of F is caused only where all of F holds, so the atoms come true
% together or not at all. (Each atom was made a default of its own: `default p & q` let p
% hold without q.) A fluent and an action in one head are at different times and stay apart.
%
% Derivation:
%   query 0: length 0; p, q statically determined, false by default unless both hold (the
%            joint default): {p,q} or neither, times r, s, w free: 2 * 8 = 16 models.
%   query 1: length 1 from -r, -s with a: r and s inertial, a may cause both; b and d actions
%            false by default, a may cause both: (neither or both of r, s) x (neither or both
%            of b, d) x (p, q jointly or not, at 0 and at 1): 2 * 2 * 4 = 16 models.
%            (w stays false without e.)
%   query 2: as query 1 but r without s at 1: UNSATISFIABLE.
%   query 3: e from a state where nothing holds, w at 1 and p, q false at 1: e may cause w
%            and, apart, h: h or not: 2 models.
%
% expect: query 0: SATISFIABLE maxstep 0 models 16
% expect: query 1: SATISFIABLE maxstep 1 models 16
% expect: query 2: UNSATISFIABLE
% expect: query 3: SATISFIABLE maxstep 1 models 2

:- constants
  p, q :: sdFluent;
  r, s, w :: inertialFluent;
  a, e :: exogenousAction;
  b, d, h :: action.

default p & q.
default -p.
default -q.
a may cause r & s.
a may cause b & d.
default -b.
default -d.
e may cause w & h.
default -h.

:- query label :: 0; maxstep :: 0.
:- query label :: 1; maxstep :: 1; 0: -r & -s & -w & a & -e.
:- query label :: 2; maxstep :: 1; 0: -r & -s & -w & a & -e; 1: r & -s.
:- query label :: 3; maxstep :: 1; 0: -p & -q & -r & -s & -w & e & -a; 1: w & -p & -q.
