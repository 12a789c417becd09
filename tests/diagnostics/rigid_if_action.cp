% `rigid c if G` constrains states; an action in G is named as such (it was reported as an
% action in the `if` part of a law with `after`, which the user did not write).
% expect-error: 6:1 the `if` part of a `rigid` law cannot mention actions
:- constants
  p :: inertialFluent; a :: exogenousAction.
rigid p if a.
:- query maxstep :: 1.
