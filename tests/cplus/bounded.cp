% Bounded: Prolog's `min` and `max` in `where` conditions and in a range bound, as CCalc
% evaluates them (clingo has no such functions; the translation writes (a+b∓|a-b|)/2).
%
% Derivation: level ranges over 0..max(3,4) = 0..4. up(X) sets level to min(level+X, 4),
% down(X) to max(level-X, 0); actions may be concurrent, and two that cause different levels
% cannot happen together.
%   query 0: length 0: the five levels: 5.
%   query 1: 3 -> 4: up(X) with X >= 1 all cause 4; up(0) causes 3 and down(X) a level below 4,
%     so exactly the non-empty subsets of up(1..4): 15.
%   query 2: 1 -> 0: likewise the non-empty subsets of down(1..4): 15.
%   query 3: 4 -> 4: up(0..4) all cause 4 (min(4+X,4)), and down(0) too; any subset of those
%     six actions (the empty one by inertia), down(X>=1) excluded: 2^6 = 64.
% Cross-check: crosscheck/bounded.py (min and max as comparisons).
%
% expect: query 0: SATISFIABLE maxstep 0 models 5
% expect: query 1: SATISFIABLE maxstep 1 models 15
% expect: query 2: SATISFIABLE maxstep 1 models 15
% expect: query 3: SATISFIABLE maxstep 1 models 64

:- sorts amount.
:- objects 0..max(3,4) :: amount.
:- variables X, Y, Z :: amount.
:- constants
  level :: inertialFluent(amount);
  up(amount), down(amount) :: exogenousAction.

up(X) causes level=Z if level=Y where Z = min(Y+X, 4).
down(X) causes level=Z if level=Y where Z = max(Y-X, 0).

:- query label :: 0; maxstep :: 0.
:- query label :: 1; maxstep :: 1; 0: level=3; 1: level=4.
:- query label :: 2; maxstep :: 1; 0: level=1; 1: level=0.
:- query label :: 3; maxstep :: 1; 0: level=4; 1: level=4.
