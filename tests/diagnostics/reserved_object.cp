% Objects named like what a formula reads otherwise: `0: c=maxstep` meant the length (1 here),
% so the query was UNSATISFIABLE, and c=false or c=none were left out of the listing as a false
% Boolean or `none` would be. `true` and `false` stay objects of sort boolean.
% expect-error: 7:12 `maxstep` cannot name an object: it is the query's length
% expect-error: 7:21 `none` cannot name an object
% expect-error: 7:27 `false` cannot name an object: it is a truth value
:- objects maxstep, none, false :: s.
:- sorts s.
:- objects a :: s; true, false :: boolean.
:- constants c :: inertialFluent(s).
:- query maxstep :: 1; 0: c=a.
