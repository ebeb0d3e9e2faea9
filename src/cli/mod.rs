//! The `sphblast` command line: `scenes`, `run`, `table` and `bench` (binary-only module).

mod args;
mod bench;
mod lab;
mod machine;
mod output;
mod plot;
mod run;
mod table;

use clap::{Parser, Subcommand};
use plot::PlotError;
use sphblast::SolverError;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Godunov-type SPH (Sirotkin & Yoh 2013) for 1D gas dynamics with strong shocks.
#[derive(Debug, Parser)]
#[command(name = "sphblast", version, about, long_about = None, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// List the scenes (name and description).
    Scenes(table::ScenesArgs),
    /// Run one scene and report errors against its reference, drifts and counters.
    Run(Box<run::RunArgs>),
    /// Run every scene with a reference with each of the paper's solvers and mode at one resolution and
    /// print (or write) a markdown table of L1 errors, steps and wall time.
    Table(table::TableArgs),
    /// Work-precision benchmark: every benchmark scene with each of the paper's solvers and mode over a
    /// ladder of resolutions; writes work_precision.csv/.md and PNGs into --out-dir.
    Bench(Box<bench::BenchArgs>),
}

/// Everything that makes the command fail, with the exit code it maps to.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A bad argument that clap could not see (cross-field constraints, ranges); exit 2.
    #[error("{0}")]
    Usage(String),
    /// An error of the solver library; exit 2 for invalid configuration, else 1.
    #[error("{0}")]
    Solver(#[from] SolverError),
    /// A file could not be written; exit 1.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A plot could not be drawn; exit 1.
    #[error("{0}")]
    Plot(#[from] PlotError),
    /// Anything else at run time; exit 1.
    #[error("{0}")]
    Failed(String),
}

impl CliError {
    fn exit_code(&self) -> ExitCode {
        match self {
            // A bad value, or a combination of options the library does not run (a solver with
            // a mode or a material it does not take): the arguments, not the run.
            CliError::Usage(_)
            | CliError::Solver(SolverError::InvalidConfig { .. } | SolverError::Unsupported(_) | SolverError::Conflict(_)) => {
                ExitCode::from(2)
            }
            _ => ExitCode::from(1),
        }
    }

    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        CliError::Io { path: path.to_path_buf(), source }
    }
}

/// Parse the command line, run the command, print any error and return the exit code.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => e.exit(),
    };
    let result = match cli.command {
        Command::Scenes(a) => table::scenes(&a),
        Command::Run(a) => run::run_command(&a),
        Command::Table(a) => table::table_command(&a),
        Command::Bench(a) => bench::bench_command(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}
