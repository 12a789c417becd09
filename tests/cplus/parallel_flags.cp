% cart.cp's queries solved by two threads: parallel solving must count the same histories.
% The flags are split as a shell splits words, so the quoted clingo options are one argument.
% expect-flags: --solver-args "-t 2 --configuration=trendy"
% expect: query 0: SATISFIABLE maxstep 4 models 1
% expect: query 1: SATISFIABLE maxstep 2 models 4
% expect: query 2: UNSATISFIABLE

:- include 'cart.cp'.
