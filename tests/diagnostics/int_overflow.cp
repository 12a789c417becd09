% clingo's integers are 32-bit and wrap silently: 100000*100000 is 1410065408 to it, which
% would make query 0 below UNSATISFIABLE. Arithmetic that can leave the range over the sorts
% of its variables and constants is an error, in laws and in queries; 46340*46340 fits.
% expect-error: 13:1 arithmetic here can reach 10000200001
% expect-error: 18:3 arithmetic here can reach -4295042950
:- sorts num; small.
:- objects 100000..100001 :: num; 46339..46340 :: small.
:- variables N :: num; S :: small.
:- constants c, d :: sdFluent; level :: inertialFluent(num).
default -c.
default -d.

caused c if true where N*N = 1410065408.
caused d if true where S*S = 2147395600.

:- query
  label :: 0;
  0: -c & level * -42950 < 0;
  maxstep :: 0.
