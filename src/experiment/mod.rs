//! The experiment that reproduces the paper's Table 1 and extends it: a grid of runs (scene ×
//! mode × target × repetition), each run a separate `causeway plan` process (clingo has
//! process-wide races, and its controls leak), rows appended to `runs.jsonl` as they finish,
//! then the table, the checks of the paper's claims, and the figures.

pub mod checks;
pub mod figures;
pub mod grid;
pub mod provenance;
pub mod rows;
pub mod runner;
pub mod scaling;
pub mod table;
