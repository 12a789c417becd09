% A ground integer with no value although its operands have one was "expected an integer: a
% ground arithmetic expression", which it is; the error names the operation instead.
% expect-error: 7:16 division by zero
% expect-error: 8:19 `mod` by zero
% expect-error: 9:16 the value is beyond 64-bit integers
:- sorts n; m; k.
:- objects 1..(7 // (2-2)) :: n.
:- objects 1..max(3 mod 0, 1) :: m.
:- objects 1..(2000000000 * 2000000000 * 3) :: k.
:- query maxstep :: 0; true.
