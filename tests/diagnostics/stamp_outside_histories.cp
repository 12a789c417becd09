% A stamp after `maxstep` or before 0 names no state of any history, so what it stamps holds at
% no length, and a range query with it would search until its time limit: the checker warns.
% Query 0 is UNSATISFIABLE at its one length; query 1 (0..3) tries every length and fails.
% expect: query 0: UNSATISFIABLE
% expect: query 1: UNSATISFIABLE
% expect-warning: 10:36 this time is outside every history
% expect-warning: 11:39 this time is outside every history
:- sorts n.
:- constants p :: inertialFluent.
:- query label :: 0; maxstep :: 1; maxstep+1: p.
:- query label :: 1; maxstep :: 0..3; -1: p.
