% A constant whose sort has no objects has no value, so no state exists and every query is
% UNSATISFIABLE; the checker says why (it said nothing). `stock(item)`, whose argument sort is
% empty, has no instances at all and gets no warning.
% expect: query 0: UNSATISFIABLE
% expect-warning: 8:3 `level` takes its values in sort `amount`, which has no objects: no state exists, so every query is unsatisfiable
:- sorts amount; item.
:- constants
  level :: inertialFluent(amount);
  stock(item) :: inertialFluent(amount).
:- query label :: 0; maxstep :: 0; true.
