% Declarations of the library domain (included by main.cp, which defines the macro n).
:- sorts idx; slot.
:- objects 1..n :: idx; s(idx) :: slot.
:- variables I :: idx; S :: slot.
:- constants
  full(slot) :: inertialFluent;
  item(slot) :: inertialFluent(idx*);
  fill(slot) :: exogenousAction.
