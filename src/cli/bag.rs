//! `wheel-reconfig bag …` (being built).

/// Subcommands of `bag`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {}

/// Runs a `bag` subcommand.
pub fn run(command: &Command) -> anyhow::Result<()> {
    match *command {}
}
