% A cycle of subsorts, located at the edge that closes it.
% expect-error: 3:23 `s` as a subsort of `t` closes a cycle
:- sorts s >> t; t >> s.
