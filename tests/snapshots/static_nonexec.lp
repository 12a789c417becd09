#program base.
% sorts
sort(step,0).
sort(boolean,(true;false)).
sort(coin,1..4).
sort(amount,0..6).
sort(with_none(amount),X) :- sort(amount,X). sort(with_none(amount),none).
#show h/3. #show o/3.
% static_nonexec.cp:31:1: values ruled out at every step
impossible(drop(C),true) :- (((C\2)+2)\2) = 0, sort(coin,C).
% static_nonexec.cp:32:1: values ruled out at every step
impossible(drop(C),false) :- C = 3, sort(coin,C).
% static_nonexec.cp:33:1: values ruled out at every step
impossible(pay,A) :- A > 3, sort(amount,A).
% static_nonexec.cp:34:1: values ruled out at every step
impossible(pay,A) :- A = 0, sort(amount,A).
% inertialFluent total
1 { h(total,V,0) : sort(amount,V) } 1.
% query 0 at static_nonexec.cp:38:36
:- not h(total,0,0).

#program step(t).
sort(step,t). sort(astep,t-1).
% exogenousAction drop(coin)
1 { o(drop(X1),V,t-1) : sort(boolean,V), not impossible(drop(X1),V) } 1 :- sort(coin,X1).
% exogenousAction pay
1 { o(pay,V,t-1) : sort(with_none(amount),V), not impossible(pay,V) } 1.
{ h(total,V,t) } :- h(total,V,t-1).
:- #count { V : h(total,V,t), sort(amount,V) } != 1.
% static_nonexec.cp:31:1: nonexecutable drop(C) where C mod 2 = 0.
 :- o(drop(C),true,t-1), (((C\2)+2)\2) = 0, sort(coin,C).
% static_nonexec.cp:32:1: nonexecutable drop(C)=false where C = 3.
 :- o(drop(C),false,t-1), C = 3, sort(coin,C).
% static_nonexec.cp:33:1: nonexecutable pay=A where A > 3.
 :- o(pay,A,t-1), A > 3, sort(amount,A).
% static_nonexec.cp:34:1: nonexecutable pay=A where A = 0.
 :- o(pay,A,t-1), A = 0, sort(amount,A).
% static_nonexec.cp:35:1: nonexecutable drop(C) & pay=A where A < 2.
 :- o(drop(C),true,t-1), o(pay,A,t-1), A < 2, sort(amount,A), sort(coin,C).
% static_nonexec.cp:36:1: pay=A causes total=A.
h(total,A,t) :- o(pay,A,t-1), sort(amount,A).

#program check(t).
#external query(t).
% query 0 at static_nonexec.cp:38:4
