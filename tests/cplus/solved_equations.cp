% `where` equations that do not stand as Var = term (gringo would enumerate the sort of the
% new count and test each value) are solved for it in the translation; the answers must be
% those of the equations as written. The snapshot (tests/snapshots/solved_equations.lp) shows
% `M = (N+K)` and `M = (N-K)`.
% A value outside 0..5 is no value of count: the law does not apply and count keeps its value.
% Query 1: only add(3) makes 2 into 5: 1 model.
% Query 2: count stays 2 with no action, add(0), take(0), and the adds and takes that would
% leave the sort: add(4), add(5), take(3), take(4), take(5): 8 models.
% Query 3: from 0, step 1 gives 0 (no action, add(0), take(0..5): 8 ways) or k in 1..5
% (add(k)); step 2 reaches 5 from c < 5 by add(5-c) alone, and stays at 5 with no action,
% add(0..5) and take(0): 8 ways. So 8*1 + 4*1 + 1*8 = 20 models.
% expect: query 1: SATISFIABLE maxstep 1 models 1
% expect: query 2: SATISFIABLE maxstep 1 models 8
% expect: query 3: SATISFIABLE maxstep 2 models 20
:- sorts num.
:- objects 0..5 :: num.
:- constants
  count :: inertialFluent(num);
  add(num), take(num) :: exogenousAction.
:- variables N, M, K :: num.
noconcurrency.

add(K) causes count=M if count=N where M - K == N.
take(K) causes count=M if count=N where N - M == K.

:- query
  label :: 1;
  maxstep :: 1;
  0: count=2;
  1: count=5.

:- query
  label :: 2;
  maxstep :: 1;
  0: count=2;
  1: count=2.

:- query
  label :: 3;
  maxstep :: 2;
  0: count=0;
  2: count=5.
