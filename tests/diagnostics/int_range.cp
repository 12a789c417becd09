% Integers beyond clingo's 32-bit numbers, written or computed: clingo's interval up to
% 2147483647 never ends, and larger values wrapped around into wrong answers.
% expect-error: 6:24 integer 2147483647 is out of range
% expect-error: 7:12 integer 2147483647 is out of range
:- sorts n; m.
:- objects 2147483640..2147483647 :: n.
:- objects 2147483646+1 :: m.
:- constants c :: inertialFluent(n).
:- query maxstep :: 0; true.
