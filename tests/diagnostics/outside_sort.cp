% A value outside the constant's sort: `jack` is an object, but not a location.
% expect-error: 6:11 `jack` is not in sort `loc`
:- sorts loc; person.
:- objects home :: loc; jack :: person.
:- constants at :: inertialFluent(loc).
caused at=jack.
