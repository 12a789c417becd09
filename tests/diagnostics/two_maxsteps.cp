% A query with two `maxstep` items: which one was meant is unknown, so it is an error.
% expect-error: 6:24 a second `maxstep` in this query
:- sorts loc.
:- objects a :: loc.
:- constants at :: inertialFluent(loc).
:- query maxstep :: 1; maxstep :: 2; true.
