% The counter only grows, so it never returns to 0: every length is unsatisfiable and a
% range up to infinity never ends by itself.
:- sorts num.
:- objects 0..3 :: num.
:- variables N :: num.
:- constants c :: inertialFluent(num); tick :: exogenousAction.
tick causes c=N+1 if c=N where N < 3.
nonexecutable tick if c=3.
:- query label :: 0; maxstep :: 0..infinity; 0: c=1; maxstep: c=0.
