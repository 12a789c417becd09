% Lua blocks that print, at their top level and in a function: the output goes to stderr,
% so stdout is the answer alone (JSON, and what `causeway test` reads).
% expect: query 0: SATISFIABLE maxstep 0 models 1
:- begin_lua.
print("loaded")
io.write("written\n")
function one(n)
  print("one", n)
  return 1
end
:- end_lua.
:- sorts num.
:- objects 0..2 :: num.
:- variables N :: num.
:- constants p(num) :: sdFluent.
default -p(N).
caused p(N) where N = @one(N).
:- query label :: 0; maxstep :: 0; 0: p(1).
