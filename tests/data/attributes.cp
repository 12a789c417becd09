% Attributes in CCalc's listing: an action with no arguments and a negative attribute value.
:- sorts delta.
:- objects -2..2 :: delta.
:- constants
  x :: inertialFluent(delta);
  shift :: exogenousAction;
  amount :: attribute(delta) of shift.
:- variables D, E :: delta.
shift causes x = E if x = D & amount = E - D.
:- query
label :: 0;
maxstep :: 1;
0: x = 1;
1: x = -1.
