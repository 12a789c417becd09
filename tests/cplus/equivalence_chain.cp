% A chain of 24 equivalences. Each side of `<->` is translated once: expanded into
% (-F ++ G) & (-G ++ F), the chain would hold 2^23 copies of p1 and never finish grounding.
% With p3..p24 true, the chain of 24 (an even number) holds exactly when p1 <-> p2.
% expect: query 0: SATISFIABLE maxstep 1 models 2
% expect: query 1: SATISFIABLE maxstep 1 models 2
% expect: query 2: SATISFIABLE maxstep 0 models 2
% expect: query 3: UNSATISFIABLE

:- constants
  p1, p2, p3, p4, p5, p6, p7, p8, p9, p10, p11, p12, p13, p14, p15, p16, p17, p18, p19, p20, p21, p22, p23, p24, q :: inertialFluent;
  a :: exogenousAction.

caused q if p1 <-> p2 <-> p3 <-> p4 <-> p5 <-> p6 <-> p7 <-> p8 <-> p9 <-> p10 <-> p11 <-> p12 <-> p13 <-> p14 <-> p15 <-> p16 <-> p17 <-> p18 <-> p19 <-> p20 <-> p21 <-> p22 <-> p23 <-> p24 after a.

% q becomes true after a exactly when p1 = p2 (two of the four states)
:- query
  label :: 0;
  maxstep :: 1;
  0: -q & a & p3 & p4 & p5 & p6 & p7 & p8 & p9 & p10 & p11 & p12 & p13 & p14 & p15 & p16 & p17 & p18 & p19 & p20 & p21 & p22 & p23 & p24;
  1: q.

% and stays false in the other two
:- query
  label :: 1;
  maxstep :: 1;
  0: -q & a & p3 & p4 & p5 & p6 & p7 & p8 & p9 & p10 & p11 & p12 & p13 & p14 & p15 & p16 & p17 & p18 & p19 & p20 & p21 & p22 & p23 & p24;
  1: -q.

% a negated equivalence: p1 and p2 differ
:- query
  label :: 2;
  maxstep :: 0;
  0: -(p1 <-> p2 <-> p3 <-> p4 <-> p5 <-> p6 <-> p7 <-> p8 <-> p9 <-> p10 <-> p11 <-> p12 <-> p13 <-> p14 <-> p15 <-> p16 <-> p17 <-> p18 <-> p19 <-> p20 <-> p21 <-> p22 <-> p23 <-> p24) & q & p3 & p4 & p5 & p6 & p7 & p8 & p9 & p10 & p11 & p12 & p13 & p14 & p15 & p16 & p17 & p18 & p19 & p20 & p21 & p22 & p23 & p24.

% p1 = p2 contradicts the negated chain
:- query
  label :: 3;
  maxstep :: 0;
  0: -(p1 <-> p2 <-> p3 <-> p4 <-> p5 <-> p6 <-> p7 <-> p8 <-> p9 <-> p10 <-> p11 <-> p12 <-> p13 <-> p14 <-> p15 <-> p16 <-> p17 <-> p18 <-> p19 <-> p20 <-> p21 <-> p22 <-> p23 <-> p24) & (p1 <-> p2) & p3 & p4 & p5 & p6 & p7 & p8 & p9 & p10 & p11 & p12 & p13 & p14 & p15 & p16 & p17 & p18 & p19 & p20 & p21 & p22 & p23 & p24.
