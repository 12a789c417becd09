//! causeway's own domain and diagnostics suites, run as users run theirs: through
//! `causeway test` (see tests/README.md for the expectation syntax).

use std::process::Command;

#[test]
fn domain_and_diagnostics_suites_pass() {
    let out = Command::new(env!("CARGO_BIN_EXE_causeway"))
        .args(["test", "tests/cplus", "tests/diagnostics", "--jobs", "2"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let summary = stdout.lines().last().unwrap_or("");
    assert!(
        out.status.success() && summary.ends_with(" passed, 0 failed"),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
