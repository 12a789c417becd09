% Convoy: a statically determined fluent caused by a comparison of two fluents' values
% (`pos(C1) > pos(C)`) among other conditions, the shape the translation splits through an
% auxiliary atom (translate.rs → project.rs; the snapshot shows it), and laws after it that
% read the result in the next transition.
%
% Derivation: lane and pos are inertial, free at 0; lane never changes; adv(C) moves a car one
% position on, never past 2. ahead(C1,C) holds iff both share a lane and pos(C1) > pos(C).
%   query 0: length 0: 2 * 2 lanes * 3 * 3 positions: 36.
%   query 1: ahead(a,b) at 0: same lane (2 of 4) and pos(a) > pos(b) (3 of 9 pairs): 6.
%   query 2: ahead(b,a) at 0 and ahead(a,b) at 1: pos(a) grows by at most 1, pos(b) never
%     falls, so pos(a)1 <= pos(a)0 + 1 <= pos(b)0 <= pos(b)1: none.
%   query 3: a at 0, b at 1, one lane; ahead(a,b) at 2: a advances twice, b never: 1.
%   query 4: both at 0 in one lane, neither ahead at 1: neither or both advance: 2.
%   query 5: the shortest length with a at 2 ahead of b from the same start as query 4 is 2,
%     with b left at 0 or 1 and a advancing twice: b stays, or advances at 0 or at 1: 3.
% Cross-check: crosscheck/convoy.py; and `causeway compare tests/cplus/convoy.cp tests/cplus/convoy.cp --encoding-b
% unprojected` (tests/compare.rs) finds the same histories without the split.
%
% expect: query 0: SATISFIABLE maxstep 0 models 36
% expect: query 1: SATISFIABLE maxstep 0 models 6
% expect: query 2: UNSATISFIABLE
% expect: query 3: SATISFIABLE maxstep 2 models 1
% expect: query 4: SATISFIABLE maxstep 1 models 2
% expect: query 5: SATISFIABLE maxstep 2 models 3

:- sorts car; lane; place.
:- objects a, b :: car; l1, l2 :: lane; 0..2 :: place.
:- variables C, C1 :: car; P :: place.

:- constants
  lane(car)      :: inertialFluent(lane);
  pos(car)       :: inertialFluent(place);
  ahead(car,car) :: sdFluent;
  adv(car)       :: exogenousAction.

adv(C) causes pos(C)=P+1 if pos(C)=P where P < 2.
nonexecutable adv(C) if pos(C)=2.

caused ahead(C1,C) if lane(C1)=lane(C) & pos(C1) > pos(C) where C\=C1.
default -ahead(C1,C).

:- query label :: 0; maxstep :: 0.
:- query label :: 1; maxstep :: 0; 0: ahead(a,b).
:- query label :: 2; maxstep :: 1; 0: ahead(b,a); 1: ahead(a,b).
:- query label :: 3; maxstep :: 2;
   0: pos(a)=0 & pos(b)=1 & lane(a)=l1 & lane(b)=l1; 2: ahead(a,b).
:- query label :: 4; maxstep :: 1;
   0: pos(a)=0 & pos(b)=0 & lane(a)=l1 & lane(b)=l1; 1: -ahead(a,b) & -ahead(b,a).
:- query label :: 5; maxstep :: 0..5;
   0: pos(a)=0 & pos(b)=0 & lane(a)=l1 & lane(b)=l1; maxstep: pos(a)=2 & ahead(a,b).
