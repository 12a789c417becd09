% `:- show` / `:- hide` choose what the listing prints, as in CCalc; the last matching pattern
% decides, and once a `show` names atoms, the others are hidden. The models stay whole.
:- sorts loc; item.
:- objects a, b :: loc; i1, i2 :: item.
:- variables L :: loc; I :: item.
:- constants
  at(item) :: inertialFluent(loc);
  lit :: inertialFluent;
  go(item,loc) :: exogenousAction;
  cnt :: inertialFluent(0..3).

go(I,L) causes at(I)=L.
noconcurrency.

:- hide all.
:- show at(I)=b; go(I,L); cnt.
:- hide go(i2,L).

:- query label :: 0; maxstep :: 1; 0: at(I)=a & lit & cnt=0; 1: at(i1)=b & at(i2)=a.
