% The two plans Cplus2ASP printed for zoo-test4 (AZ examples/cplus/zoo.sh), written as queries
% over ../shared's zoo files: each fixes the printed states and the printed true actions. Under
% the C+ semantics of the files neither is a history, so the recorded "SAT at 4" of query 1 (and
% the plan behind "SAT at 3" of query 0) cannot be reproduced, and causeway answers 5 for query 1.
%
% Which laws they break (state 2 of both: Homer and Jumbo, both large, at position 7, nobody
% mounted; step 0 of query 0: Homer moves and opens the gate at once):
%   query 11 (the peer's query 1 plan) breaks zoo-animals.cp:52 only. With that law commented
%     out it is a history.
%   query 10 (the peer's query 0 plan) breaks zoo-animals.cp:52 and zoo-actions.cp:33. With
%     both commented out it is a history.
% Both laws have a `where X@<Y` condition. Commenting out all five laws of the zoo files with
% `where …@<…` (zoo-actions.cp:33,104, zoo-animals.cp:52, zoo-movement.cp:32,35) reproduces
% every zoo entry of expected.json, including query 1 at 4, and makes both plans histories:
% the transcripts behave as if the peer never applied those laws.
%
% The include reaches ../shared beside the repository; .ci/run runs this file only there.
%
% expect: query 10: UNSATISFIABLE
% expect: query 11: UNSATISFIABLE
% expect-warning: ../../../shared/cplus-examples/cplus2asp/zoo/zoo-actions.cp:157:51 incomplete statement
% expect-warning: ../../../shared/cplus-examples/cplus2asp/zoo/zoo-animals.cp:43:1 dropped
% expect-warning: ../../../shared/cplus-examples/cplus2asp/zoo/zoo-test4.cp:41:1 dropped

:- include '../../../shared/cplus-examples/cplus2asp/zoo/zoo-test4.cp'.

% Query 0 as Cplus2ASP answered it.
:- query
label :: 10;
maxstep :: 3;
0: -opened(gateAO) & pos(homer)=7 & pos(jumbo)=1;
0: move(homer,8) & move(jumbo,4) & open(homer,gateAO);
1: opened(gateAO) & pos(homer)=8 & pos(jumbo)=4;
1: move(homer,7) & move(jumbo,7);
2: opened(gateAO) & pos(homer)=7 & pos(jumbo)=7;
2: move(homer,4) & move(jumbo,8);
3: opened(gateAO) & pos(homer)=4 & pos(jumbo)=8.

% Query 1 as Cplus2ASP answered it.
:- query
label :: 11;
maxstep :: 4;
0: -opened(gateAO) & pos(homer)=7 & pos(jumbo)=1;
0: move(jumbo,4) & open(homer,gateAO);
1: opened(gateAO) & pos(homer)=7 & pos(jumbo)=4;
1: move(jumbo,7);
2: opened(gateAO) & pos(homer)=7 & pos(jumbo)=7;
2: move(homer,4) & move(jumbo,8);
3: opened(gateAO) & pos(homer)=4 & pos(jumbo)=8;
3: move(homer,2);
4: opened(gateAO) & pos(homer)=2 & pos(jumbo)=8.
