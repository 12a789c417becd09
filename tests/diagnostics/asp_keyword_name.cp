% `not` as a name: clingo reads it as negation, so the translation could not be read and the
% error pointed into the generated program (<string>:4:9). Each use is located here.
% expect-error: 7:10 `not` is a keyword of ASP (clingo's negation)
% expect-error: 8:12 `not` is a keyword of ASP (clingo's negation)
% expect-error: 10:14 `not` is a keyword of ASP (clingo's negation)
:- sorts s.
:- sorts not.
:- objects not :: s.
:- constants c :: inertialFluent(s).
:- constants not :: exogenousAction.
:- objects a :: s.
:- query maxstep :: 1; 0: c=a.
