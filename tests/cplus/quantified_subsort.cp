% A quantified or schematic variable of a wider sort than the argument it fills: B ranges over
% big, p takes obj, a subsort of big. The instances with B = z (not an obj) are left out, under
% B's own binder, or of the schematic item. (The restriction was put beside the whole query
% item, where B is not bound: clingo stopped on an unsafe variable, exit 4, for queries 2, 3,
% 4 and 6; in laws it became an unrelated "some obj exists"; and a schematic item demanded it
% of every B, so queries 7 and 8 had no model.)
%
% Derivation: p(x), p(y) are free at 0 (4 states); q holds iff both p hold, r iff neither.
%   query 0: 4 models.   query 1: q: p(x) & p(y): 1.   query 2: every p: 1.
%   query 3: no p: 1.    query 4: some p false: 3.    query 5: r: no p: 1.
%   query 6: exists B with B = z or p(B): z is not an obj, so some p: 3.
%   query 7: p(B) for every B that is an obj: 1.   query 8: -p(B) likewise: 1.
%
% expect: query 0: SATISFIABLE maxstep 0 models 4
% expect: query 1: SATISFIABLE maxstep 0 models 1
% expect: query 2: SATISFIABLE maxstep 0 models 1
% expect: query 3: SATISFIABLE maxstep 0 models 1
% expect: query 4: SATISFIABLE maxstep 0 models 3
% expect: query 5: SATISFIABLE maxstep 0 models 1
% expect: query 6: SATISFIABLE maxstep 0 models 3
% expect: query 7: SATISFIABLE maxstep 0 models 1
% expect: query 8: SATISFIABLE maxstep 0 models 1

:- sorts big >> obj.
:- objects x, y :: obj; z :: big.
:- variables B :: big.
:- constants p(obj) :: inertialFluent; q, r :: sdFluent.

caused q if [/\B | p(B)].
default -q.
caused r if -[\/B | p(B)].
default -r.

:- query label :: 0; maxstep :: 0.
:- query label :: 1; maxstep :: 0; 0: q.
:- query label :: 2; maxstep :: 0; 0: [/\B | p(B)].
:- query label :: 3; maxstep :: 0; 0: -[\/B | p(B)].
:- query label :: 4; maxstep :: 0; 0: [\/B | -p(B)].
:- query label :: 5; maxstep :: 0; 0: r.
:- query label :: 6; maxstep :: 0; 0: [\/B | B = z ++ p(B)].
:- query label :: 7; maxstep :: 0; 0: p(B).
:- query label :: 8; maxstep :: 0; 0: -p(B).
