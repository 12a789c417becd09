% A cart on a track 0..6 moves by the average of its old and new velocity (the law of
% spacecraft, Lee & Lifschitz 2003, section 7). The new position depends on the two velocities
% only through their sum, so the translation factors that sum out of the law's rule
% (src/cplus/factor.rs; snapshot tests/snapshots/cart.lp).
%
% Velocity is -2, 0 or 2 (push and brake change it by 2), so the sum of two is always even.
% From (pos, vel): idle gives (pos+vel, vel), push (vel < 2) gives (pos+vel+1, vel+2),
% brake (vel > -2) gives (pos+vel-1, vel-2); a position off the track is caused by no law,
% and pos, a simple fluent, then has no value: no such transition.
%
% Derivation. Over a history v0..vk the cart moves v1 + ... + v(k-1) + (v0+vk)/2.
%   query 0: from (0,0) to (6,0): with v0 = vk = 0 it moves v1+...+v(k-1) <= 2(k-1), so k >= 4;
%            at k = 4, v1 = v2 = v3 = 2: push, idle, idle, brake, one history.
%   query 1: every history of length 2 from (0,0): after one step (0,0) (idle) or (1,2)
%            (push; brake would reach -1); from (0,0) the same two again, from (1,2) idle
%            (3,2) or brake (2,0), push not executable at vel 2: 4 histories.
%   query 2: (6,0) within 3 steps: impossible (query 0), at every length 0..3.
%   query 3: from (6,0) back to 0 at rest: the mirror of query 0, 4 steps, one history.
%
% expect: query 0: SATISFIABLE maxstep 4 models 1
% expect: query 1: SATISFIABLE maxstep 2 models 4
% expect: query 2: UNSATISFIABLE
% expect: query 3: SATISFIABLE maxstep 4 models 1

:- sorts place; speed.
:- objects 0..6 :: place; -2..2 :: speed.
:- variables P :: place; V, V1 :: speed.
:- constants
  pos :: simpleFluent(place);
  vel :: inertialFluent(speed);
  push, brake :: exogenousAction.

push causes vel = V+2 if vel = V.
brake causes vel = V-2 if vel = V.
nonexecutable push if vel = V where V+2 > 2.
nonexecutable brake if vel = V where V-2 < -2.
nonexecutable push & brake.

caused pos = P+((V+V1)//2) if vel = V1
  after vel = V & pos = P where P+((V+V1)//2) >= 0 & P+((V+V1)//2) =< 6.

:- query label :: 0; maxstep :: 0..10; 0: pos = 0 & vel = 0; maxstep: pos = 6 & vel = 0.
:- query label :: 1; maxstep :: 2; 0: pos = 0 & vel = 0.
:- query label :: 2; maxstep :: 0..3; 0: pos = 0 & vel = 0; maxstep: pos = 6 & vel = 0.
:- query label :: 3; maxstep :: 0..10; 0: pos = 6 & vel = 0; maxstep: pos = 0 & vel = 0.
