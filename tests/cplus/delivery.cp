% Delivery: attributes of actions, explicit and bare-sort rigid constants, an sdFluent with a
% default, rigid constants made free by `exogenous` laws, a simpleFluent over `box+none`, `constraint … after`, `always`, a nonexecutable
% conjunction of actions with term order in `where`, and a constant-to-constant condition.
%
% Derivation: carry(X) moves X to its destination attribute dest(X), which is none exactly
% when carry(X) does not occur; carrying to where the box is is nonexecutable; only one box at
% a time (x @< y); only boxes not at home may be carried (always); a fragile box must not end at
% home after being carried (constraint). last is caused to be the carried box or none at steps
% after 0 and is free at 0 (3 values); together is determined by at(x)=at(y).
%   query 0: carry(x) with dest b, nothing else; last at 0 free: 3.
%   query 1: x is at home, so it cannot be carried and stays at a: none.
%   query frag: x fragile must be carried home to b: none.
%   query 3: home=a, x at a cannot move; y may be carried to a only if not fragile.
%     No action: fragile(x), fragile(y) free (4); carry(y): fragile(x) free (2); times last at 0
%     (3): 18.
% Cross-check: crosscheck/delivery.py.
%
% expect: query 0: SATISFIABLE maxstep 1 models 3
% expect: query 1: UNSATISFIABLE
% expect: query frag: UNSATISFIABLE
% expect: query 3: SATISFIABLE maxstep 1 models 18

:- sorts place; box.
:- objects a, b :: place; x, y :: box.
:- variables P :: place; X, X1 :: box.

:- constants
  at(box)      :: inertialFluent(place);
  last         :: simpleFluent(box+none);
  together     :: sdFluent;
  home         :: rigid(place);
  fragile(box) :: boolean;
  carry(box)   :: exogenousAction;
  dest(box)    :: attribute(place) of carry(box).

carry(X) causes at(X)=P if dest(X)=P.
nonexecutable carry(X) if at(X)=P & dest(X)=P.
nonexecutable carry(X) & carry(X1) where X @< X1.
always carry(X) ->> at(X)\=home.
constraint at(X)\=home after fragile(X) & carry(X).
caused last=X after carry(X).
caused last=none after -carry(x) & -carry(y).
caused together if at(x)=at(y).
default -together.
exogenous home.
exogenous fragile(X).

:- query label :: 0; maxstep :: 1;
  0: at(x)=a & at(y)=a & home=b & -fragile(x) & -fragile(y);
  maxstep: at(x)=b & at(y)=a.

:- query label :: 1; maxstep :: 1;
  0: home=a & at(x)=a;
  1: at(x)=b.

:- query label :: frag; maxstep :: 1;
  0: at(x)=a & at(y)=b & home=b & fragile(x);
  maxstep: at(x)=b.

:- query label :: 3; maxstep :: 1;
  0: at(x)=a & at(y)=b & home=a.
