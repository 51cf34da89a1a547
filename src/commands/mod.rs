//! One module per subcommand; `run` dispatches.

mod attribute;
mod check;
mod convert;
mod generate;
mod generated;
mod highlight;
mod info;

use anyhow::{Context, Result};

use crate::Status;
use crate::cli::{Cli, Command};

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<Status> {
    if let Some(n) = cli.global.threads {
        anyhow::ensure!(n >= 1, "--threads must be at least 1");
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("cannot start the thread pool")?;
    }
    let g = &cli.global;
    match cli.command {
        Command::Generate(args) => generate::run(g, args),
        Command::Info(args) => info::run(g, args),
        Command::Check(args) => check::run(g, args),
        Command::Convert(args) => convert::run(g, args),
        Command::Attribute(args) => attribute::run(g, args),
        Command::Highlight(args) => highlight::run(g, args),
        Command::Completions(args) => generated::completions(args),
        Command::Man(args) => generated::man(args),
    }
}
