//! Evaluation of ground integer expressions: range bounds, `maxAdditive`, `maxstep`, macro
//! conditions. Division and `mod` follow Prolog's `//` and `mod` (truncating division,
//! modulo with the sign of the divisor), as CCalc evaluates them.

use super::syntax::{BinOp, Expr, ExprKind};

/// The largest magnitude of an integer in a description. clingo's numbers are 32-bit, and an
/// interval ending at `i32::MAX` never ends; beyond that, values would wrap around silently.
pub const INT_LIMIT: i64 = i32::MAX as i64 - 1;

/// The error for an integer beyond [`INT_LIMIT`], or `None` if it is within.
pub fn out_of_range(n: i64) -> Option<String> {
    (n.abs() > INT_LIMIT).then(|| format!("integer {n} is out of range: clingo's numbers lie within ±{INT_LIMIT}"))
}

/// The value of a ground integer expression; `names` resolves identifiers such as `maxAdditive`.
pub fn ground_int(e: &Expr, names: &dyn Fn(&str) -> Option<i64>) -> Option<i64> {
    match &e.kind {
        ExprKind::Int(n) => Some(*n),
        ExprKind::Group(a) => ground_int(a, names),
        ExprKind::Neg(a) => ground_int(a, names)?.checked_neg(),
        ExprKind::Ident(n) => names(n),
        ExprKind::App(f, args) if f == "abs" && args.len() == 1 => ground_int(&args[0], names)?.checked_abs(),
        ExprKind::App(f, args) if (f == "min" || f == "max") && args.len() == 2 => {
            let (a, b) = (ground_int(&args[0], names)?, ground_int(&args[1], names)?);
            Some(if f == "min" { a.min(b) } else { a.max(b) })
        }
        ExprKind::Bin(op, a, b) if op.is_arithmetic() => {
            arith(*op, ground_int(a, names)?, ground_int(b, names)?)
        }
        _ => None,
    }
}

pub fn arith(op: BinOp, a: i64, b: i64) -> Option<i64> {
    match op {
        BinOp::Add => a.checked_add(b),
        BinOp::Sub => a.checked_sub(b),
        BinOp::Mul => a.checked_mul(b),
        BinOp::Div => a.checked_div(b),
        BinOp::Mod => (b != 0).then(|| a.rem_euclid(b) + if b < 0 && a.rem_euclid(b) != 0 { b } else { 0 }),
        _ => None,
    }
}

/// The truth of a ground comparison or conjunction of integers, if it is one.
pub fn ground_truth(e: &Expr) -> Option<bool> {
    let none = |_: &str| None;
    match &e.kind {
        ExprKind::Group(a) => ground_truth(a),
        ExprKind::Neg(a) => ground_truth(a).map(|v| !v),
        ExprKind::Bin(BinOp::And, a, b) => Some(ground_truth(a)? && ground_truth(b)?),
        ExprKind::Bin(BinOp::Or, a, b) => Some(ground_truth(a)? || ground_truth(b)?),
        ExprKind::Bin(op, a, b) if op.is_comparison() => {
            let (x, y) = (ground_int(a, &none)?, ground_int(b, &none)?);
            Some(match op {
                BinOp::Eq => x == y,
                BinOp::Neq => x != y,
                BinOp::Lt | BinOp::TermLt => x < y,
                BinOp::Gt | BinOp::TermGt => x > y,
                BinOp::Le | BinOp::TermLe => x <= y,
                _ => x >= y,
            })
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prolog_mod_takes_the_divisor_sign() {
        assert_eq!(arith(BinOp::Mod, 7, 2), Some(1));
        assert_eq!(arith(BinOp::Mod, -7, 2), Some(1));
        assert_eq!(arith(BinOp::Mod, 7, -2), Some(-1));
        assert_eq!(arith(BinOp::Div, -7, 2), Some(-3));
        assert_eq!(arith(BinOp::Div, 1, 0), None);
    }
}
