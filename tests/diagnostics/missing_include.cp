% An include that names no file (neither `nowhere` nor `nowhere.cp` exists).
% expect-error: 3:12 included file `nowhere` not found
:- include 'nowhere'.
