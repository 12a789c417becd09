% A `where` goal reading a fluent has no time to read it at: an error, not a silent answer.
% expect-error: 11:27 `where` conditions cannot mention `pos`
:- sorts place.
:- objects a, b, c :: place.
:- variables L :: place.
:- constants pos :: inertialFluent(place); go(place) :: exogenousAction.
:- begin_asp.
near(a,b). near(b,a). near(b,c). near(c,b).
:- end_asp.
go(L) causes pos=L.
nonexecutable go(L) where -near(pos,L).
noconcurrency.
:- query label :: 0; maxstep :: 0..3; 0: pos=a; maxstep: pos=c.
