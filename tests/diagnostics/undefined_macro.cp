% A range bound names a macro that no file defines.
% expect-error: 5:6 `n` has no integer value here
:- sorts num.
:- objects
  0..n      :: num.
