% An include that names a directory: said as such, not as "not found".
% expect-error: 3:12 included file `..` is a directory
:- include '..'.
