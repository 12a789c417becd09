//! causeway: C+ action descriptions on answer-set solving, and the perception-integrated
//! planning system of Duff, Erdem and Patoglu on top of it.
//!
//! Data flows one way: text → AST → checked description → ASP program → clingo → answers →
//! report. Perception sits behind the narrow [`oracle::Oracle`] trait; the solver side never
//! sees point clouds. See ARCHITECTURE.md for the code map.

pub mod cli;
pub mod compare;
pub mod cplus;
pub mod diag;
pub mod experiment;
pub mod lua;
pub mod oracle;
pub mod perception;
pub mod planning;
pub mod solve;
pub mod workbench;
