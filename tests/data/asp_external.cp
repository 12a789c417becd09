% An ASP block's external atom keeps its default (false) in the search, so the constraint
% below never applies: the switch may be on or off at 0, two histories of length 0.
% A ground program dump must say the same (only the query's external is on there).
:- constants
  on :: inertialFluent.

:- begin_asp.
#external blocked.
:- blocked.
:- end_asp.

:- query label :: 0; maxstep :: 0.
