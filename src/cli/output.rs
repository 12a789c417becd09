//! Writing results to standard output. A reader that stops early (`causeway perceive … | head
//! -1`) closes the pipe; that is a normal end of the output, where `println!` would panic.

use std::io::{self, Write};

/// Write `text` to standard output; a closed pipe ends the output quietly.
pub fn emit(text: &str) -> Result<(), String> {
    let mut out = io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => Err(format!("cannot write the output: {e}")),
        _ => Ok(()),
    }
}
