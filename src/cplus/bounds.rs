//! How large the integer arithmetic of a law or query item can get, over its variables' and
//! constants' sorts. clingo computes with 32-bit integers and wraps without a word (`N*N` with
//! N = 100000 is 1410065408 to it), so arithmetic that can leave that range would give wrong
//! answers silently; the checker reports it instead.

use super::desc::{Description, Domain, Formula, Head, LawBody, Term};
use super::syntax::BinOp;
use crate::oracle::Value;
use std::collections::HashMap;

/// The largest magnitude clingo's integers hold.
pub const LIMIT: i128 = i32::MAX as i128;

/// The first value beyond [`LIMIT`] that some arithmetic of the formulas (and law body) can
/// take, if any.
pub fn overflow(desc: &Description, vars: &[(String, Domain)], body: Option<&LawBody>, formulas: &[&Formula]) -> Option<i128> {
    let mut b = Bounds { desc, vars: vars.iter().cloned().collect(), beyond: None };
    if let Some(body) = body {
        match body {
            LawBody::Causal { head, cond, prior } => {
                if let Head::Atom(c, v) | Head::Default(c, v) = head {
                    b.terms(c.args.iter().chain([v]));
                }
                b.formula(cond);
                prior.iter().for_each(|p| b.formula(p));
            }
            LawBody::Increment { action, target, amount, cond } => {
                b.formula(action);
                b.terms(&target.args);
                b.term(amount);
                b.formula(cond);
            }
        }
    }
    formulas.iter().for_each(|f| b.formula(f));
    b.beyond
}

struct Bounds<'a> {
    desc: &'a Description,
    vars: HashMap<String, Domain>,
    beyond: Option<i128>,
}

impl Bounds<'_> {
    /// Visit terms for what they can reach, their own intervals unused.
    fn terms<'t>(&mut self, ts: impl IntoIterator<Item = &'t Term>) {
        for t in ts {
            self.term(t);
        }
    }

    fn formula(&mut self, f: &Formula) {
        match f {
            Formula::Atom(c, v) => self.terms(c.args.iter().chain([v])),
            Formula::VarAtom { value, .. } => self.terms([value]),
            Formula::Cmp(_, a, b) => self.terms([a, b]),
            Formula::Pred { args, .. } => self.terms(args),
            Formula::InSort(t, _) => self.terms([t]),
            Formula::Not(x) | Formula::At(_, x) => self.formula(x),
            Formula::And(xs) | Formula::Or(xs) => xs.iter().for_each(|x| self.formula(x)),
            Formula::Iff(x, y) => {
                self.formula(x);
                self.formula(y);
            }
            Formula::Quant { vars, body, .. } => {
                let saved = self.vars.clone();
                self.vars.extend(vars.iter().cloned());
                self.formula(body);
                self.vars = saved;
            }
            Formula::True | Formula::False => {}
        }
    }

    /// The interval of an integer term; `None` where it is not known to be an integer (an
    /// object, the horizon, a Lua result, whose values clingo checks itself).
    fn term(&mut self, t: &Term) -> Option<(i128, i128)> {
        let r = match t {
            Term::Int(n) => Some((*n as i128, *n as i128)),
            Term::Var(v) => self.vars.get(v).and_then(|d| self.domain(*d)),
            Term::Const(c) => {
                self.terms(&c.args);
                self.domain(self.desc.constants[c.id].domain)
            }
            Term::Obj(_, args) | Term::Call(_, args) => {
                self.terms(args);
                None
            }
            Term::At(time, inner) => {
                self.term(time);
                self.term(inner)
            }
            Term::Maxstep => None,
            Term::Neg(a) => self.term(a).map(|(lo, hi)| (-hi, -lo)),
            Term::Abs(a) => self.term(a).map(|(lo, hi)| if lo >= 0 { (lo, hi) } else if hi <= 0 { (-hi, -lo) } else { (0, hi.max(-lo)) }),
            Term::Arith(op, a, b) => {
                let (x, y) = (self.term(a), self.term(b));
                let ((alo, ahi), (blo, bhi)) = (x?, y?);
                let magnitude = |lo: i128, hi: i128| lo.abs().max(hi.abs());
                Some(match op {
                    BinOp::Add => (alo + blo, ahi + bhi),
                    BinOp::Sub => (alo - bhi, ahi - blo),
                    BinOp::Mul => {
                        let p = [alo * blo, alo * bhi, ahi * blo, ahi * bhi];
                        (*p.iter().min().unwrap(), *p.iter().max().unwrap())
                    }
                    // Truncating division never grows the dividend; `mod` is written as
                    // ((x\y)+y)\y, whose middle term reaches twice the divisor.
                    BinOp::Div => (-magnitude(alo, ahi), magnitude(alo, ahi)),
                    _ => (-2 * magnitude(blo, bhi), 2 * magnitude(blo, bhi)),
                })
            }
        };
        if let Some((lo, hi)) = r {
            let worst = if hi > LIMIT { hi } else { lo };
            if (hi > LIMIT || lo < -LIMIT) && self.beyond.is_none() {
                self.beyond = Some(worst);
            }
        }
        r
    }

    fn domain(&self, d: Domain) -> Option<(i128, i128)> {
        let s = &self.desc.sorts[d.sort];
        if s.horizon.is_some() {
            return None;
        }
        let ints = s.members.iter().filter_map(|v| if let Value::Int(n) = v { Some(*n as i128) } else { None });
        let (lo, hi) = ints.fold((None, None), |(lo, hi): (Option<i128>, Option<i128>), n| (Some(lo.map_or(n, |l| l.min(n))), Some(hi.map_or(n, |h| h.max(n)))));
        Some((lo?, hi?))
    }
}
