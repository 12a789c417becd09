% Macros that each use the one before twice double at every level: 2^24 copies of `c=a` ran
% out of memory (5 GB at 2^39) instead of ending; past a million terms the statement is an error.
% A macro that uses itself ends at its depth limit; neither leaves errors of placeholders behind.
% expect-error: 10:15 macro `loop` expands too deeply
% expect-error: 37:4 macros make this statement larger than 1000000 terms
:- sorts s.
:- objects a :: s.
:- constants c :: inertialFluent(s).
:- macros
  loop(#1) -> loop(#1);
  m0 -> c=a;
  m1 -> m0 & m0;
  m2 -> m1 & m1;
  m3 -> m2 & m2;
  m4 -> m3 & m3;
  m5 -> m4 & m4;
  m6 -> m5 & m5;
  m7 -> m6 & m6;
  m8 -> m7 & m7;
  m9 -> m8 & m8;
  m10 -> m9 & m9;
  m11 -> m10 & m10;
  m12 -> m11 & m11;
  m13 -> m12 & m12;
  m14 -> m13 & m13;
  m15 -> m14 & m14;
  m16 -> m15 & m15;
  m17 -> m16 & m16;
  m18 -> m17 & m17;
  m19 -> m18 & m18;
  m20 -> m19 & m19;
  m21 -> m20 & m20;
  m22 -> m21 & m21;
  m23 -> m22 & m22;
  m24 -> m23 & m23.
:- query maxstep :: 0; 0: c=loop(a).
:- query maxstep :: 0; 0: m24.
