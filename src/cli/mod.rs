//! Command-line shell: parses arguments with clap and hands each subcommand to its module.
//! Every subcommand takes `--json` and then prints one JSON object with SI units in the
//! field names; errors go to stderr with a non-zero exit code.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

pub mod bag;
pub mod node;
pub mod optimize;
pub mod output;
pub mod plant;
pub mod record;
pub mod replay;
pub mod safe_out;
pub mod simulate;
pub mod soils;
pub mod table;
pub mod wheel;

/// Wheel radius/width selection for a rocker-bogie rover with reconfigurable wheels.
#[derive(Debug, Parser)]
#[command(name = "wheel-reconfig", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the built-in soils with their parameters and units.
    Soils(soils::Args),
    /// Single-wheel test rig: sinkage, contact angles, drawbar pull, torque at a load and slip.
    Wheel(Box<wheel::Args>),
    /// Rocker-bogie design optimisation (thesis chapter 3).
    Optimize(optimize::Args),
    /// Look-up table: score metrics, show the table, look a terrain up.
    #[command(subcommand)]
    Table(table::Command),
    /// Simulate the rocker-bogie plant on a terrain or course (thesis 4.5).
    Simulate(Box<simulate::Args>),
    /// Inspect rosbag2 MCAP bags.
    #[command(subcommand)]
    Bag(bag::Command),
    /// Replay recorded bags through the controller and the full plant model.
    Replay(Box<replay::Args>),
    /// The onboard ROS 2 node (`--ros-args` as in ROS 2; `--check` resolves and exits).
    Node(node::Args),
    /// HIL plant node: the rover model in (a multiple of) real time over DDS.
    Plant(Box<plant::Args>),
    /// Record the node's and plant's topics over DDS into a rosbag2 MCAP.
    Record(record::Args),
}

/// Runs the command line and maps errors to exit codes (1: bad input or failed run; 3:
/// `replay --baseline` regression gate failed).
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    // Commands whose product is stdout end quietly on a closed pipe; the DDS commands keep
    // SIGPIPE ignored (their sockets must not kill them).
    if !matches!(
        cli.command,
        Command::Node(_) | Command::Plant(_) | Command::Record(_)
    ) {
        safe_out::default_sigpipe();
    }
    let result = match &cli.command {
        Command::Soils(a) => soils::run(a),
        Command::Wheel(a) => wheel::run(a),
        Command::Optimize(a) => optimize::run(a),
        Command::Table(c) => table::run(c),
        Command::Simulate(a) => simulate::run(a),
        Command::Bag(c) => bag::run(c),
        Command::Replay(a) => replay::run(a),
        Command::Node(a) => node::run(a),
        Command::Plant(a) => plant::run(a),
        Command::Record(a) => record::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            if e.downcast_ref::<crate::replay::gate::GateFailed>()
                .is_some()
            {
                ExitCode::from(crate::replay::gate::EXIT_GATE_FAILED)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
