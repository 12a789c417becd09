% A `where` goal of the ASP program with a rigid constant as an argument: `near(home,L)`.
:- sorts place.
:- objects a, b, c :: place.
:- variables L :: place.
:- constants home :: place; pos :: inertialFluent(place); go(place) :: exogenousAction.
:- begin_asp.
near(a,b). near(b,a). near(b,c). near(c,b).
:- end_asp.
home=b.
go(L) causes pos=L.
nonexecutable go(L) where -near(home,L).
noconcurrency.
:- query label :: 0; maxstep :: 0..3; 0: pos=b; maxstep: pos=c.
