% Two lights, each toggled by its own action; included by toggle-in-2.cp and toggle-in-3.cp,
% whose queries ask for the same goal at other lengths.
:- sorts
  light.
:- objects
  l1, l2 :: light.
:- variables
  L :: light.
:- constants
  on(light) :: inertialFluent;
  toggle(light) :: exogenousAction.
toggle(L) causes on(L) if -on(L).
toggle(L) causes -on(L) if on(L).
