% An incomplete final statement (as at the end of zoo-actions.cp) is skipped with a warning and
% the query is still answered: at is free at 0 (2 values) and stays: 2 models.
% expect: query 0: SATISFIABLE maxstep 1 models 2
% expect-warning: 8:23 incomplete statement `NOOP` at the end of the file (no terminating period); skipped
:- sorts loc.
:- objects home, work :: loc.
:- constants at :: inertialFluent(loc).
:- query maxstep :: 1.NOOP
