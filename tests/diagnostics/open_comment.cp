% A block comment that is never closed: it used to swallow the rest of the file silently
% (here the law `caused at=a`, so the query had 2 models instead of 1), even with --strict.
% expect-error: 8:1 unterminated comment
:- sorts loc.
:- objects a, b :: loc.
:- constants at :: inertialFluent(loc).
:- query maxstep :: 0; true.
/* forgot to close
caused at=a.
