% Do a, b and c once each, one at a time: 6 plans of length 3, 24 of length 4 (one idle
% step). tests/watcher.rs forbids some of them from inside the solver.
:- sorts item.
:- objects a, b, c :: item.
:- variables I :: item.
:- constants done(item) :: inertialFluent; do(item) :: exogenousAction.
do(I) causes done(I).
nonexecutable do(I) if done(I).
noconcurrency.
:- query label :: 0; maxstep :: 0..4; 0: [/\I | -done(I)]; maxstep: [/\I | done(I)].
