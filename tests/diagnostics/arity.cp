% A constant used with the wrong number of arguments.
% expect-error: 7:8 `at` takes 1 argument, not 2
% expect-error: 8:8 `at` takes 1 argument, not 0
:- sorts loc; person.
:- objects home :: loc; jack :: person.
:- constants at(person) :: inertialFluent(loc).
caused at(jack, home)=home.
caused at=home.
