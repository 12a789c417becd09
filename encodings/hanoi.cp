% Towers of Hanoi in C+: three disks (a larger number is a larger disk) on three pegs. A disk
% sits on a peg or on a larger disk; one clear disk moves at a time. Shortest plan: 2^3-1 = 7.

:- sorts
  loc >> disk;
  loc >> peg.

:- objects
  1..3            :: disk;
  p1, p2, p3      :: peg.

:- variables
  D, D1           :: disk;
  L               :: loc.

:- constants
  on(disk)        :: inertialFluent(loc);
  move(disk, loc) :: exogenousAction.

move(D, L) causes on(D)=L.

% the moved disk is clear, the target is clear, larger disks never go onto smaller ones
nonexecutable move(D, L) if on(D1)=D.
nonexecutable move(D, L) if on(D1)=L where D1 \= D.
nonexecutable move(D, D1) where D >= D1.
nonexecutable move(D, L) if on(D)=L.

noconcurrency.

:- query
  label :: 0;
  maxstep :: 0..infinity;
  0: on(3)=p1 & on(2)=3 & on(1)=2;
  maxstep: on(3)=p3 & on(2)=3 & on(1)=2.
