% The built-in sorts keep their meaning; declaring one is an error, not a silent no-op.
% expect-error: 4:10 `step` is a built-in sort
% expect-error: 4:16 `boolean` is a built-in sort
:- sorts step; boolean; place.
:- objects a, b :: place.
:- constants at :: inertialFluent(place).
:- query maxstep :: 0; 0: at=a.
