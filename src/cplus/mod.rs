//! The C+ frontend: from text to a checked action description.
//!
//! `parse` turns one file into syntax; `load` reads a description from its files (includes,
//! macros); `check` resolves names and sorts into a [`check::Description`]; `translate` turns
//! that into an ASP program for the solver.

mod bounds;
pub mod check;
pub mod desc;
mod equations;
pub mod eval;
mod factor;
pub mod load;
pub mod parse;
mod project;
pub mod read;
pub mod syntax;
pub mod translate;
