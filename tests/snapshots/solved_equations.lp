#program base.
% sorts
sort(step,0).
sort(boolean,(true;false)).
sort(num,0..5).
#show h/3. #show o/3.
% inertialFluent count
1 { h(count,V,0) : sort(num,V) } 1.
% query 1 at solved_equations.cp:29:3
:- not h(count,2,0).

#program step(t).
sort(step,t). sort(astep,t-1).
{ h(count,V,t) } :- h(count,V,t-1).
:- #count { V : h(count,V,t), sort(num,V) } != 1.
% exogenousAction add(num)
1 { o(add(X1),V,t-1) : sort(boolean,V) } 1 :- sort(num,X1).
% exogenousAction take(num)
1 { o(take(X1),V,t-1) : sort(boolean,V) } 1 :- sort(num,X1).
% noconcurrency
:- #count { add(X1),true : o(add(X1),true,t-1), sort(num,X1); take(X1),true : o(take(X1),true,t-1), sort(num,X1) } > 1.
% solved_equations.cp:23:1: add(K) causes count=M if count=N where M - K == N.
h(count,M,t) :- o(add(K),true,t-1), h(count,N,t-1), M = (N+K), sort(num,K), sort(num,M), sort(num,N).
% solved_equations.cp:24:1: take(K) causes count=M if count=N where N - M == K.
h(count,M,t) :- o(take(K),true,t-1), h(count,N,t-1), M = (N-K), sort(num,K), sort(num,M), sort(num,N).

#program check(t).
#external query(t).
% query 1 at solved_equations.cp:26:4
:- query(t), not h(count,5,1).
:- query(t), t < 1.
