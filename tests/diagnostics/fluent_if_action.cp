% A fluent caused `if` an action, without `after`: neither a static nor a dynamic law of C+,
% so an error (it used to ground a rule that redefined the state's atom in the next step,
% which clingo refused or, for other queries, answered wrongly). `caused false if …` and
% action heads may mention both.
% expect-error: 11:1 the `if` part mentions actions
% expect-error: 12:1 the `if` part mentions actions
:- constants
  p :: inertialFluent;
  inc :: exogenousAction;
  big :: rigid.
caused p if inc.
default big if -inc.
caused false if p & inc.
caused inc if -p.
