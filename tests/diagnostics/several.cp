% Several errors in one file are all reported in one run.
% expect-error: 9:14 undeclared identifier `nowhere`
% expect-error: 10:14 undeclared variable `X`
% expect-error: 11:8 `at` takes 0 arguments, not 1
% expect-error: 12:30 undeclared identifier `mars`
:- sorts loc.
:- objects home :: loc.
:- constants at :: inertialFluent(loc); go :: exogenousAction.
go causes at=nowhere.
go causes at=X.
caused at(home)=home.
:- query maxstep :: 1; 0: at=mars.
