% A syntax error (missing `;` between sorts) is reported at the offending token; the parser
% resumes after the next period, so the undeclared sort in the later statement is reported too.
% expect-error: 5:12 syntax error
% expect-error: 6:17 undeclared sort `c`
:- sorts a b.
:- objects x :: c.
