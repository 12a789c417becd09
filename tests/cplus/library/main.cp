% Library: includes of several files in one directive (quoted and bare names) with a macro
% defined before them that parameterises them, object constructors `s(idx)`, a sort with `*`,
% a macro with a `#1` parameter, show, a begin_asp block whose facts a `where` goal uses.
% sorts.cp and rules.cp have no expectations of their own.
%
% Derivation: slots s(1), s(2); a slot that is not full holds item none; a full slot holds an
% item (1 or 2). fill(S) makes S full, and sets its item to I only where good(I), which the ASP
% block states for 1 only, so filling s(2) leaves a full slot without item: impossible.
% One fill per step (noconcurrency), never of a full slot.
%   query 0 (length 0): per slot empty (1) or full with item 1 or 2 (2): 3*3 = 9.
%   query 1: s(1) full as soon as possible from empty slots: length 1, fill(s(1)): 1.
%   query 2: s(2) can never become full: none within 1..2.
%   query 3: fill_at(1) at 0: s(1) empty at 0, s(2) in any of its 3 states: 3.
% Cross-check: crosscheck/library.py.
%
% expect: query 0: SATISFIABLE maxstep 0 models 9
% expect: query 1: SATISFIABLE maxstep 1 models 1
% expect: query 2: UNSATISFIABLE
% expect: query 3: SATISFIABLE maxstep 1 models 3

:- macros n -> 2; fill_at(#1) -> fill(s(#1)).
:- include 'sorts.cp'; rules.

:- begin_asp.
good(1).
:- end_asp.

:- show full(S); item(S).

:- query label :: 0; maxstep :: 0.

:- query label :: 1; maxstep :: 1..3;
  0: -full(s(1)) & -full(s(2));
  maxstep: full(s(1)).

:- query label :: 2; maxstep :: 1..2;
  0: -full(s(1)) & -full(s(2));
  maxstep: full(s(2)).

:- query label :: 3; maxstep :: 1;
  0: fill_at(1).
