% Towers of Hanoi with four disks and a range that starts above 0, so that the pipeline must do
% what clingo's incmode does below the minimum length (solve, and fail by a constraint).
% Shortest plan: 2^4-1 = 15.

:- sorts
  loc >> disk;
  loc >> peg.

:- objects
  1..4            :: disk;
  p1, p2, p3      :: peg.

:- variables
  D, D1           :: disk;
  L               :: loc.

:- constants
  on(disk)        :: inertialFluent(loc);
  move(disk, loc) :: exogenousAction.

move(D, L) causes on(D)=L.

nonexecutable move(D, L) if on(D1)=D.
nonexecutable move(D, L) if on(D1)=L where D1 \= D.
nonexecutable move(D, D1) where D >= D1.
nonexecutable move(D, L) if on(D)=L.

noconcurrency.

:- query
  label :: 0;
  maxstep :: 3..infinity;
  0: on(4)=p1 & on(3)=4 & on(2)=3 & on(1)=2;
  maxstep: on(4)=p3 & on(3)=4 & on(2)=3 & on(1)=2.
