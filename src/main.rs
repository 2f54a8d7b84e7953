//! The `wheel-reconfig` command line.

fn main() -> std::process::ExitCode {
    wheel_reconfig::cli::main()
}
