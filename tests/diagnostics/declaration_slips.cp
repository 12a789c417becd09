% Declarations that are legal but almost certainly slips: a variable declared again over
% another sort, and an empty range (its sort has no objects, so every query is UNSAT).
% expect-warning: 8:14 variable `X` declared again
% expect-warning: 6:28 the range 1..0 is empty
:- sorts s; t; n.
:- objects a :: s; b :: t; 1..0 :: n.
:- variables X :: s.
:- variables X :: t.
