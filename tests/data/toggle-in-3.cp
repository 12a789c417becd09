% toggle.cp's lights, l1 on after exactly 3 steps (compare solves each side at its own query's length).
:- include 'toggle.cp'.
:- query
  label :: 0;
  maxstep :: 3;
  0: -on(l1) & -on(l2);
  maxstep: on(l1).
