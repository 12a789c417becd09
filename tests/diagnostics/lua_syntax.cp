% Lua's syntax error at its line in the file; nothing else is reported about the calls, as
% what the block defines is unknown. Python blocks are dropped.
% expect-error: 11:1 Lua: unexpected symbol near 'end'
% expect-warning: 15:1 `begin_python` blocks are not supported
:- constants
  p, q :: sdFluent.

:- begin_lua.
function f(x)
  return x +
end
:- end_lua.

:- begin_python.
def g(x):
    return x
:- end_python.

caused p where @f(1) = 2.
caused q where @double(1) = 2.
