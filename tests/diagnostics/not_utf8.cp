% A file in Latin-1 (an old CCalc file's accented comment): the error names the line and
% column of the first byte that is not UTF-8, not only "stream did not contain valid UTF-8".
% expect-error: 4:9 the file is not UTF-8 text (byte 0xE9 here)
% Le café ouvre.
:- sorts s.
