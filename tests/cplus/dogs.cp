% Dogs: abAction with `unless`, a simpleFluent made inertial by an `inertial` law, a
% non-exogenous action made exogenous by an `exogenous` law, `may cause`, an action caused by
% a static law on actions, `possibly caused` and `default` for actions.
%
% Derivation: feed(D) makes fed(D) true unless broken; broken is false unless caused, and is
% caused when both dogs are fed at once. rain may make each dog wet (wet is inertial, nothing
% dries a dog). bark(D) is false by default and possibly true when fed(D) is false at the start
% of the transition.
%   query 0: feeding both at once breaks the bowl, so neither becomes fed: none.
%   query 1: feed(rex) alone; rain no (1) or yes with each dog wet or not (4) = 5; both dogs
%     hungry at 0 so each may bark (4): 20.
%   query wet: no feeding, dogs fed so no barking; rex wet at 2, fido dry throughout:
%     rain at 0 and rex wet at 1 (rain at 1 free: 2), rain at 0 and rex dry at 1 then rain at 1
%     (1), no rain at 0 then rain at 1 (1): 4.
% Cross-check: crosscheck/dogs.py.
%
% expect: query 0: UNSATISFIABLE
% expect: query 1: SATISFIABLE maxstep 1 models 20
% expect: query wet: SATISFIABLE maxstep 2 models 4

:- sorts dog.
:- objects rex, fido :: dog.
:- variables D :: dog.

:- constants
  fed(dog)  :: simpleFluent;
  wet(dog)  :: inertialFluent;
  feed(dog) :: exogenousAction;
  rain      :: action;
  bark(dog) :: action;
  broken    :: abAction.

inertial fed(D).
exogenous rain.
feed(D) causes fed(D) unless broken.
caused broken if feed(rex) & feed(fido).
rain may cause wet(D).
default -bark(D).
possibly caused bark(D) if -fed(D).

:- query label :: 0; maxstep :: 1;
  0: -fed(rex) & -fed(fido) & -wet(rex) & -wet(fido);
  1: fed(rex) & fed(fido).

:- query label :: 1; maxstep :: 1;
  0: -fed(rex) & -fed(fido) & -wet(rex) & -wet(fido);
  1: fed(rex) & -fed(fido).

:- query label :: wet; maxstep :: 2;
  0: -wet(rex) & -wet(fido) & fed(rex) & fed(fido);
  0: -feed(rex) & -feed(fido);
  1: -feed(rex) & -feed(fido);
  maxstep: wet(rex) & -wet(fido).
