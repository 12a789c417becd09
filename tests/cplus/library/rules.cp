% Laws of the library domain (included by main.cp).
fill(S) causes full(S).
fill(s(I)) causes item(s(I))=I where good(I).
nonexecutable fill(S) if full(S).
caused item(S)=none if -full(S).
impossible full(S) & item(S)=none.
noconcurrency.
