% Lua functions and constructed objects: an argument `f(a)` arrives as the string "f(a)",
% and a function returns a constructed object the same way, so the identity gives every
% box back (`same` holds of both) and `@wrap(a)` names the box f(a) only.
% expect: query 0: SATISFIABLE maxstep 0 models 1
% expect: query 1: UNSATISFIABLE

:- begin_lua.
function id(x) return x end
function wrap(x) return "f(" .. x .. ")" end
:- end_lua.

:- sorts
  item; box.
:- objects
  a, b :: item;
  f(item) :: box.
:- constants
  same(box), mark(box) :: sdFluent.
:- variables
  B :: box.

default -same(B).
caused same(B) where B = @id(B).
default -mark(B).
caused mark(B) where B = @wrap(a).

:- query
  label :: 0;
  maxstep :: 0;
  0: same(f(a)) & same(f(b)) & mark(f(a)) & -mark(f(b)).

:- query
  label :: 1;
  maxstep :: 0;
  0: mark(f(b)).
