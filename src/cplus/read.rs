//! The frontend in one call: files to a checked description, with every diagnostic.

use super::check::{CheckOptions, check};
use super::desc::Description;
use super::load::load;
use crate::diag::{Diagnostics, SourceMap};
use std::path::PathBuf;

/// Read, expand and check a description. The result is usable only when `diags` has no errors.
pub fn read_description(paths: &[PathBuf], opts: &CheckOptions, strict: bool) -> (Description, SourceMap, Diagnostics) {
    let mut sources = SourceMap::default();
    let mut diags = Diagnostics::default();
    let loaded = load(paths, &mut sources, &mut diags);
    let desc = check(&loaded, opts, &mut diags);
    if strict {
        diags.make_strict();
    }
    (desc, sources, diags)
}
