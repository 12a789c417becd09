% Blocks world in C+: blocks on the table or on each other, one move at a time.
% The query asks for the shortest plan that reverses a tower of four blocks.

:- sorts
  location >> block.

:- objects
  a, b, c, d     :: block;
  table          :: location.

:- variables
  B, B1, B2      :: block;
  L              :: location.

:- constants
  loc(block)     :: inertialFluent(location);
  move(block, location) :: exogenousAction.

% a move puts the block where it was sent
move(B, L) causes loc(B)=L.

% only clear blocks move, and only onto clear blocks or the table
nonexecutable move(B, L) if loc(B1)=B.
nonexecutable move(B, B1) if loc(B2)=B1.
nonexecutable move(B, L) if loc(B)=L.
nonexecutable move(B, B).

% at most one block on any block
constraint loc(B)=loc(B1) ->> loc(B)=table where B @< B1.

noconcurrency.

:- query
  label :: 0;
  maxstep :: 0..infinity;
  0: loc(a)=table & loc(b)=a & loc(c)=b & loc(d)=c;
  maxstep: loc(d)=table & loc(c)=d & loc(b)=c & loc(a)=b.
