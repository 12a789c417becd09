% A Lua function that fails for one argument: the run ends with Lua's message, the call
% and the line, exit code 1 (bad input), and nothing is answered.
:- begin_lua.
function half(n)
  if n % 2 == 1 then error("odd: " .. n) end
  return n // 2
end
:- end_lua.
:- sorts num.
:- objects 0..3 :: num.
:- variables N, M :: num.
:- constants small(num) :: sdFluent.
default -small(N).
caused small(N) where M = @half(N) & M < 1.
:- query maxstep :: 0.
