% junk_final.cp under --strict: the skipped fragment is an error.
% expect-flags: --strict
% expect-error: 7:23 incomplete statement `NOOP` at the end of the file (no terminating period); skipped
:- sorts loc.
:- objects home, work :: loc.
:- constants at :: inertialFluent(loc).
:- query maxstep :: 1.NOOP
