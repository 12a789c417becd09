% An include cycle: recursive_a includes recursive_b, which includes recursive_a again.
% expect-error: recursive_b.cp:2:12 recursive include of recursive_a.cp
:- include 'recursive_b.cp'.
:- sorts s.
