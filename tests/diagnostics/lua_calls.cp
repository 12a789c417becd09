% Calls of Lua functions: a function the blocks do not define, a call outside `where` (the
% grounder computes it, so it cannot depend on the state), a call used as a formula.
% expect-error: 13:16 no Lua function `double`
% expect-error: 14:13 it may appear in `where` conditions only
% expect-error: 15:16 `@f(…)` is a term, not a formula
:- constants
  p, q :: sdFluent.

:- begin_lua.
function f(x) return x + 1 end
:- end_lua.

caused p where @double(1) = 2.
caused q if @f(1) = 2.
caused q where @f(1).
