% Time stamps that may fall outside the history: `maxstep-1:` at maxstep 0, and a stamp given by
% a variable that ranges past the horizon. A stamped formula whose time lies outside the history
% (0..maxstep, or 0..maxstep-1 when it mentions actions) is false, whatever is inside it: so
% `T: at\=a` is false, and `-(T: at=a)` true, for every T past the horizon.
%
% Derivation: from any location a history may stay (no action) or go to one of the two others,
% so each state has 3 successors. Every query starts at b.
%   query 0: maxstep-1 is -1 at length 0, so it fails there; at length 1 at(0)=b is not a: 3.
%   query 1: fails at 0 likewise; at length 1 the action at 0 is not go(a): stay or go(c): 2.
%   query 2: for T past the horizon (T: at\=a) is false, so only length 3 can satisfy it; then
%            every state is b or c: stay or switch at each step, 2^3 = 8.
%   query 3: at c at some time within the history: not at length 0 (at b); at length 1 by go(c): 1.
%   query 4: never at a within the history; (T: at=a) past the horizon is false, so its
%            negation holds, and length 0 has the one history at b: 1.
% Cross-check: crosscheck/stamps.py.
%
% expect: query 0: SATISFIABLE maxstep 1 models 3
% expect: query 1: SATISFIABLE maxstep 1 models 2
% expect: query 2: SATISFIABLE maxstep 3 models 8
% expect: query 3: SATISFIABLE maxstep 1 models 1
% expect: query 4: SATISFIABLE maxstep 0 models 1

:- sorts loc; stepnum.
:- objects a, b, c :: loc; 0..3 :: stepnum.
:- variables L :: loc; T :: stepnum.
:- constants at :: inertialFluent(loc); go(loc) :: exogenousAction.

go(L) causes at=L.
nonexecutable go(L) if at=L.
noconcurrency.

:- query label :: 0; maxstep :: 0..2; 0: at=b; maxstep-1: at\=a.
:- query label :: 1; maxstep :: 0..2; 0: at=b; maxstep-1: -go(a).
:- query label :: 2; maxstep :: 0..3; 0: at=b; [/\T | (T: at\=a)].
:- query label :: 3; maxstep :: 0..3; 0: at=b; [\/T | (T: at=c)].
:- query label :: 4; maxstep :: 0..3; 0: at=b; -[\/T | (T: at=a)].
