//! The integration modes on one domain and scene: when perception is asked, and what the
//! planner does with the answers.
//!
//! - `none`: no external laws; plans are classified afterwards by the validator only.
//! - `pre`: every object recognised first, the external predicates answered while grounding.
//! - `pre-lazy`: as `pre`, but grounding's oracle calls trigger only the recognitions needed.
//! - `filt`: plan without the external laws, replay each plan against perception, reject the
//!   infeasible ones with a clause and continue the same enumeration.
//! - `repl`: as `filt`, but each failure is generalised into nogoods (`nogood`) that are added
//!   as a program part, and the planner replans.

use super::plan::{Plan, State};
use super::problem::Problem;
use super::nogood::generalise;
use super::replay::{Ask, replay};
use crate::oracle::{Oracle, OracleError, Value};
use crate::perception::Perception;
use crate::solve::{History, OracleCalls, Search, Verdict};
use std::cell::RefCell;
use std::rc::Rc;
use std::str::FromStr;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    None,
    Pre,
    PreLazy,
    Filt,
    Repl,
}

impl Mode {
    pub const ALL: [Mode; 5] = [Mode::None, Mode::Pre, Mode::PreLazy, Mode::Filt, Mode::Repl];

    pub fn as_str(self) -> &'static str {
        match self {
            Mode::None => "none",
            Mode::Pre => "pre",
            Mode::PreLazy => "pre-lazy",
            Mode::Filt => "filt",
            Mode::Repl => "repl",
        }
    }

    /// Are the external predicates answered while grounding?
    pub fn grounds_externals(self) -> bool {
        matches!(self, Mode::Pre | Mode::PreLazy)
    }
}

impl FromStr for Mode {
    type Err = String;
    fn from_str(s: &str) -> Result<Mode, String> {
        Mode::ALL.into_iter().find(|m| m.as_str() == s).ok_or_else(|| {
            let names: Vec<&str> = Mode::ALL.iter().map(|m| m.as_str()).collect();
            format!("unknown mode `{s}` (expected one of {})", names.join(", "))
        })
    }
}

impl std::fmt::Display for Mode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A perception session shared between the planner's oracle and the report.
#[derive(Clone)]
pub struct SharedPerception(pub Rc<RefCell<Perception>>);

impl Oracle for SharedPerception {
    fn predicates(&self) -> Vec<(String, usize)> {
        self.0.borrow().predicates()
    }
    fn holds(&mut self, name: &str, args: &[Value]) -> Result<bool, OracleError> {
        self.0.borrow_mut().holds(name, args)
    }
}

/// Ask through the cached oracle; a failed answer is an error.
pub fn asker(calls: &Rc<RefCell<OracleCalls>>) -> impl FnMut(&str, &[Value]) -> Result<bool, OracleError> + '_ {
    move |name, args| {
        let mut c = calls.borrow_mut();
        c.ask(name, args.to_vec()).ok_or_else(|| OracleError(c.error.clone().unwrap_or_default()))
    }
}

/// One plan the mode produced and how the mode judged it.
#[derive(Clone, Debug)]
pub struct Judged {
    pub plan: Plan,
    pub feasible: bool,
}

/// The per-model hook of `filt` and `repl`: replay each plan against perception.
pub struct Checker {
    pub mode: Mode,
    pub initial: State,
    pub calls: Rc<RefCell<OracleCalls>>,
    /// Every plan checked, in order.
    pub judged: Vec<Judged>,
    /// Learned constraints not yet handed to the solver.
    pending: Vec<String>,
    pub nogoods: usize,
    /// Plans accepted so far, for `repl`: each replan must not find them again.
    accepted_blocks: Vec<String>,
    pub wanted: usize,
    /// The first failure of the oracle or of the plan's decoding.
    pub error: Option<String>,
}

impl Checker {
    pub fn new(mode: Mode, initial: State, calls: Rc<RefCell<OracleCalls>>, wanted: usize) -> Checker {
        Checker { mode, initial, calls, judged: Vec::new(), pending: Vec::new(), nogoods: 0, accepted_blocks: Vec::new(), wanted, error: None }
    }
}

impl Search for Checker {
    fn on_model(&mut self, history: &History, _horizon: u32) -> Verdict {
        if self.error.is_some() {
            return Verdict::Stop;
        }
        let plan = match Plan::from_actions(&history.actions) {
            Ok(p) => p,
            Err(e) => {
                self.error = Some(e);
                return Verdict::Stop;
            }
        };
        let calls = self.calls.clone();
        let mut ask = asker(&calls);
        let ask: &mut Ask = &mut ask;
        let violation = match replay(&self.initial, &plan, ask) {
            Ok((v, _)) => v,
            Err(e) => {
                self.error = Some(format!("perception failure: {e}"));
                return Verdict::Stop;
            }
        };
        let feasible = violation.is_none();
        let actions: Vec<(String, u32)> = plan.moves.iter().enumerate().map(|(k, m)| (m.to_string(), k as u32)).collect();
        self.judged.push(Judged { plan, feasible });
        match (violation, self.mode) {
            (None, Mode::Repl) => {
                let body: Vec<String> = actions.iter().map(|(a, k)| format!("o({a},true,{k})")).collect();
                // Only at this length: query(n) is true only while length n is solved.
                let n = actions.len();
                self.accepted_blocks.push(format!(":- {}, query({n}), t = {n}.", body.join(", ")));
                Verdict::Accept
            }
            (None, _) => Verdict::Accept,
            (Some(_), Mode::Filt) => Verdict::Reject(actions),
            (Some(v), _) => match generalise(&v, ask, "t") {
                Ok(ng) if !ng.is_empty() => {
                    self.nogoods += ng.len();
                    self.pending.extend(ng);
                    Verdict::Replan
                }
                Ok(_) => {
                    self.error = Some(format!("plan not executable on the perceived state: {v}"));
                    Verdict::Stop
                }
                Err(e) => {
                    self.error = Some(format!("perception failure: {e}"));
                    Verdict::Stop
                }
            },
        }
    }

    fn learned(&mut self, param: &str) -> Vec<String> {
        if self.pending.is_empty() && self.accepted_blocks.is_empty() {
            return Vec::new();
        }
        let mut rules: Vec<String> = std::mem::take(&mut self.pending);
        rules.append(&mut self.accepted_blocks);
        vec![rename_param(&rules.join("\n"), param)]
    }

    fn longer(&self, accepted: usize) -> bool {
        accepted < self.wanted
    }

    fn rejects(&self) -> bool {
        self.mode == Mode::Filt
    }
}

/// The hook of `none`, `pre` and `pre-lazy`: every model is a plan.
pub struct Collect {
    pub wanted: usize,
}

impl Search for Collect {
    fn on_model(&mut self, _: &History, _: u32) -> Verdict {
        Verdict::Accept
    }
    fn longer(&self, accepted: usize) -> bool {
        accepted < self.wanted
    }
}

/// Learned rules are written over the step constant `t`; the translation may have chosen
/// another name for it.
fn rename_param(rules: &str, param: &str) -> String {
    if param == "t" {
        return rules.to_string();
    }
    let mut out = String::with_capacity(rules.len());
    let mut prev: Option<char> = None;
    let chars: Vec<char> = rules.chars().collect();
    for (i, &c) in chars.iter().enumerate() {
        let next = chars.get(i + 1).copied();
        let word = |x: Option<char>| x.is_some_and(|x| x.is_ascii_alphanumeric() || x == '_');
        if c == 't' && !word(prev) && !word(next) {
            out.push_str(param);
        } else {
            out.push(c);
        }
        prev = Some(c);
    }
    out
}

/// The problem a mode plans on, as C+ text.
pub fn problem_text(problem: &Problem, source: &str, mode: Mode) -> String {
    problem.to_cplus(source, mode.grounds_externals())
}
