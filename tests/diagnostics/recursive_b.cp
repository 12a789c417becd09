% Included by recursive_a.cp (no expectations of its own).
:- include 'recursive_a.cp'.
