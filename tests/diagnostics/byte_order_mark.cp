:- sorts s. :- objects a :: s. :- constants c :: inertialFluent(s). caused c=b.
% A file that begins with a byte-order mark (as Windows editors save UTF-8): columns on line 1
% count from after it, as editors show them; they were 3 too many.
% expect-error: 1:78 undeclared identifier `b`
