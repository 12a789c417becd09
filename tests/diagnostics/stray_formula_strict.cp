% stray_formula.cp under --strict: the stray formula is an error.
% expect-flags: --strict
% expect-error: 8:1 time-stamped formula outside a query (CCalc ignored it); skipped
:- sorts loc.
:- objects home, work :: loc.
:- constants at :: inertialFluent(loc).
:- query maxstep :: 1; 0: at=home.
1: at=work.
