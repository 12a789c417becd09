% Grounding this takes far longer than a second (4.5 million constraints a state), so a short
% --timeout ends the run while clingo is still grounding.
:- sorts n.
:- objects 0..3000 :: n.
:- variables X, Y :: n.
:- constants p(n) :: inertialFluent.
caused false if p(X) & p(Y) where X < Y.
:- query maxstep :: 0..3; 0: p(5).
