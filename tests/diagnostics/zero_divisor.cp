% clingo drops a rule instance whose division or `mod` is by zero: the law does not apply
% there, without a word. The checker warns where a divisor can be zero over the sorts, and not
% where a comparison of the same `where` excludes the zero or the divisor never reaches it.
% Query 1: a(0) leaves c as it is (6 // 0 has no value), a(1) too (6 is not in n), a(2) and
% a(3) make c 3 and 2; so no action, a(0) and a(1): 3 models.
% Query 2: d and e stay 0 without an action; a(0) makes e 3, a(1) e 1, a(2) d 1, a(3) d 0 and
% e 3 // 7 = 0: 2 models.
% Query 3: c = 6 // e holds for e = 2, c = 3 and e = 3, c = 2 (6 is not in n, e = 0 has no
% value), with d free: 2 * 4 = 8 models.
% expect: query 1: SATISFIABLE maxstep 1 models 3
% expect: query 2: SATISFIABLE maxstep 1 models 2
% expect: query 3: SATISFIABLE maxstep 0 models 8
% expect-warning: 23:1 a divisor here is zero where N = 0
% expect-warning: 42:3 a divisor here is zero where e = 0
:- sorts n.
:- objects 0..3 :: n.
:- constants
  c, d, e :: inertialFluent(n);
  a(n) :: exogenousAction.
:- variables N, M :: n.
noconcurrency.

a(N) causes c=M where M = 6 // N.
a(N) causes d=M where N \= 0 & M = 3 mod N.
a(N) causes e=M where M = 3 // (2*N+1).

:- query
  label :: 1;
  maxstep :: 1;
  0: c=0 & d=0 & e=0;
  1: c=0.

:- query
  label :: 2;
  maxstep :: 1;
  0: c=0 & d=0 & e=0;
  1: d=0 & e=0.

:- query
  label :: 3;
  maxstep :: 0;
  0: c = 6 // e.
