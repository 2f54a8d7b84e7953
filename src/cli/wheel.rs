//! `wheel-reconfig wheel` (being built).

/// Arguments of `wheel`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `wheel`.
pub fn run(_args: &Args) -> anyhow::Result<()> {
    anyhow::bail!("'wheel' is not built yet")
}
