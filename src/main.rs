//! The `causeway` command: a thin shell over the library (see `cli`).

fn main() -> std::process::ExitCode {
    causeway::cli::run()
}
