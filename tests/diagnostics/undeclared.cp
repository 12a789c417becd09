% An undeclared identifier and an undeclared variable in laws.
% expect-error: 7:11 undeclared identifier `office`
% expect-error: 8:11 undeclared variable `L`
:- sorts loc.
:- objects home, work :: loc.
:- constants at :: inertialFluent(loc).
caused at=office.
caused at=L.
