//! `pymesh`: PyMesh's geometry-processing toolkit as one command-line binary.
//!
//! The binary only parses arguments, plans I/O, calls the libraries and reports;
//! no geometry lives here.

mod alloc;
mod cli;
mod cli_boolean;
mod cli_cleanup;
mod cli_query;
mod cli_tet;
mod cli_triangle;
mod commands;
mod io_plan;
mod mapped;
mod progress;
mod report;

use std::process::ExitCode;

/// How a command ended, as an exit code: 0 yes, 1 a check answered no, 2 error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Success (0).
    Success,
    /// A check ran and answered "no" (1).
    Failure,
}

fn main() -> ExitCode {
    alloc::tune();
    let cli = match cli::parse() {
        Ok(cli) => cli,
        Err(code) => return code,
    };
    match commands::run(cli) {
        Ok(Status::Success) => ExitCode::SUCCESS,
        Ok(Status::Failure) => ExitCode::from(1),
        Err(err) => {
            if is_broken_pipe(&err) {
                return ExitCode::SUCCESS;
            }
            eprintln!("pymesh: error: {err:#}");
            ExitCode::from(2)
        }
    }
}

/// A closed stdout (`pymesh info x | head`) is not an error (as ripgrep does).
fn is_broken_pipe(err: &anyhow::Error) -> bool {
    err.chain().any(|e| {
        e.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}
