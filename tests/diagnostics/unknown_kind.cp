% An unknown constant kind.
% expect-error: 5:20 unknown constant kind `wobblyFluent`
:- sorts loc.
:- objects home :: loc.
:- constants at :: wobblyFluent(loc).
