% Only the even values may be chosen: `even` is answered by an oracle during grounding.
:- sorts num.
:- objects 1..6 :: num.
:- variables N :: num.
:- constants pick :: exogenousAction(num); last :: inertialFluent(num+none).
pick=N causes last=N where even(N).
nonexecutable pick=N where -even(N).
:- query label :: 0; maxstep :: 1; 0: last=none.
:- query label :: 1; maxstep :: 2; 0: last=none; maxstep: last=5.
