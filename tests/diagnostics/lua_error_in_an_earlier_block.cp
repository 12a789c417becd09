% The top level of a second Lua block calls a function of the first, which fails: the error
% is on the line of the first block where Lua raised it, not on a line of the second.
% expect-error: 6:1 Lua: boom
:- begin_lua.
function g()
  error("boom")
end
:- end_lua.

:- begin_lua.
local x = 1
g()
:- end_lua.
:- sorts num.
:- objects 0..2 :: num.
