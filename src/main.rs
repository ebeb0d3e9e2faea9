//! The `sphblast` command line (see `sphblast --help`).

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
