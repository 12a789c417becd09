% Arithmetic as in CCalc, whose terms are Prolog's: a prefix `-` after an operator, or before a
% digit, negates the number (`2 * -1 + 5` is 3, not 2 * -(1+5)); `mod` takes the divisor's sign
% (-3 mod 2 = 1, 1 mod -2 = -1); `//` truncates toward zero (-7 // 2 = -3).
%
% Derivation: d is exogenous over -9..9 at maxstep 0, so every query that pins d has one model;
% the value each query equates d with is worked out in its own comment. odd(N) is caused exactly
% for N mod 2 = 1, which under Prolog's mod holds for -9, -7, …, 7, 9 (negative odd numbers too).
%   query 6: the odd facts hold whatever d is: 19 models.
% Cross-check: crosscheck/arithmetic.py (the values written out as numbers).
%
% expect: query 0: SATISFIABLE maxstep 0 models 1
% expect: query 1: SATISFIABLE maxstep 0 models 1
% expect: query 2: SATISFIABLE maxstep 0 models 1
% expect: query 3: SATISFIABLE maxstep 0 models 1
% expect: query 4: SATISFIABLE maxstep 0 models 1
% expect: query 5: SATISFIABLE maxstep 0 models 1
% expect: query 6: SATISFIABLE maxstep 0 models 19
% expect: query 7: SATISFIABLE maxstep 0 models 1

:- sorts num.
:- objects -9..9 :: num.
:- variables N :: num.
:- constants d :: num; odd(num) :: sdFluent.

exogenous d.
caused odd(N) if true where N mod 2 = 1.
default -odd(N).

% 2 * (-1) + 5 = 3
:- query label :: 0; maxstep :: 0; 0: d = 2 * -1 + 5 & d = 3.
% 3 - (-1) = 4; (-2) * (-1) - 3 = -1
:- query label :: 1; maxstep :: 0; 0: d = 3 - -1 & d = 4 & - 2 * -1 - 3 = -1.
% d + (-2) = -1, so d = 1
:- query label :: 2; maxstep :: 0; 0: d + -2 = -1 & d = 1.
% (-3) mod 2 = 1
:- query label :: 3; maxstep :: 0; 0: d = (-3) mod 2 & d = 1.
% 1 mod (-2) = -1
:- query label :: 4; maxstep :: 0; 0: d = 1 mod -2 & d = -1.
% -7 // 2 = -3
:- query label :: 5; maxstep :: 0; 0: d = -7 // 2 & d = -3.
:- query label :: 6; maxstep :: 0; 0: odd(-9) & odd(-3) & odd(-1) & odd(1) & odd(9) & -odd(-2) & -odd(0) & -odd(8).
% the smallest odd number, through a stamped quantifier
:- query label :: 7; maxstep :: 0; 0: odd(d) & -[\/N | odd(N) & N < d].
