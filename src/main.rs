//! The `hotadvisor` binary: the command line over the library. Flags, `--help`, progress bars,
//! Ctrl-C and exit codes live here ([`cli`], [`interrupt`]); everything they call is the
//! `hotadvisor` library. Library errors say what is wrong in the library's terms; the CLI
//! names the flag that fixes it.

mod cli;
mod interrupt;

fn main() -> std::process::ExitCode {
    cli::main()
}
