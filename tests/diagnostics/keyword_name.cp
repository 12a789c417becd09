% A law keyword used as a constant's name: the syntax error says it is a keyword.
% expect-error: 6:3 keyword of the language
:- sorts s.
:- objects a :: s.
:- constants
  by :: inertialFluent(s).
