//! `wheel-reconfig optimize` (being built).

/// Arguments of `optimize`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `optimize`.
pub fn run(_args: &Args) -> anyhow::Result<()> {
    anyhow::bail!("'optimize' is not built yet")
}
