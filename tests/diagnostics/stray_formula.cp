% A stray time-stamped formula after a query (as in multiple-monkey-test) is skipped with a
% warning; the query is answered: at=home at 0 and inertia keep it: 1 model.
% expect: query 0: SATISFIABLE maxstep 1 models 1
% expect-warning: 9:1 time-stamped formula outside a query (CCalc ignored it); skipped
:- sorts loc.
:- objects home, work :: loc.
:- constants at :: inertialFluent(loc).
:- query maxstep :: 1; 0: at=home.
1: at=work.
