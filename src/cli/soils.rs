//! `wheel-reconfig soils` (being built).

/// Arguments of `soils`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `soils`.
pub fn run(_args: &Args) -> anyhow::Result<()> {
    anyhow::bail!("'soils' is not built yet")
}
