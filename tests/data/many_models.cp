% 2^24 histories of length 0: far more than a second's enumeration.
:- sorts bit.
:- objects 1..24 :: bit.
:- constants on(bit) :: inertialFluent.
:- query maxstep :: 0; true.
