% `min` and `max` are binary, as in Prolog.
% expect-error: 6:40 `min` takes two arguments
:- sorts amount.
:- objects 0..4 :: amount.
:- variables X, Y :: amount.
caused false if true where X = Y & X = min(Y).
