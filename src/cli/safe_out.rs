//! Signals and pipes for the commands that write files: SIGINT/SIGTERM remove the temporary
//! files of outputs still being written ([`crate::fsio`]'s registry) and exit 130/143, as a
//! shell reports a command killed by those signals; a closed stdout (`| head -1`) ends the
//! command quietly as `ls | head` does (SIGPIPE's default action) instead of a panic.

use std::sync::Once;

static INSTALL: Once = Once::new();

/// Installs the SIGINT/SIGTERM handler once (a thread waiting on tokio's signal streams).
/// Not for the DDS commands, which handle SIGINT themselves to stop cleanly.
pub fn install_cleanup() {
    INSTALL.call_once(|| {
        let (ready_tx, ready_rx) = std::sync::mpsc::channel();
        let spawned = std::thread::Builder::new()
            .name("signal-cleanup".into())
            .spawn(move || {
                use tokio::signal::unix::{signal, SignalKind};
                let rt = match tokio::runtime::Builder::new_current_thread()
                    .enable_io()
                    .build()
                {
                    Ok(rt) => rt,
                    Err(_) => {
                        let _ = ready_tx.send(());
                        return;
                    }
                };
                let code = rt.block_on(async {
                    let (Ok(mut int), Ok(mut term)) = (
                        signal(SignalKind::interrupt()),
                        signal(SignalKind::terminate()),
                    ) else {
                        let _ = ready_tx.send(());
                        return None;
                    };
                    let _ = ready_tx.send(());
                    tokio::select! {
                        _ = int.recv() => Some(130),
                        _ = term.recv() => Some(143),
                    }
                });
                if let Some(code) = code {
                    crate::fsio::remove_temps();
                    eprintln!("interrupted: temporary output files removed");
                    std::process::exit(code);
                }
            });
        if spawned.is_ok() {
            // The handlers are in place once the thread says so.
            let _ = ready_rx.recv();
        }
    });
}

/// Restores SIGPIPE's default action (the Rust runtime ignores it, so a write to a closed
/// pipe became a panic in `println!`). Only for commands whose stdout is their product.
pub fn default_sigpipe() {
    // SAFETY: setting a signal disposition to SIG_DFL at start-up, before any other thread
    // runs, has no memory-safety preconditions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

/// A progress bar on stderr for long work: drawn only when stderr is a terminal and the
/// output is not `--json` (hidden otherwise), and only once the work has run ~2 s.
pub fn progress_bar(len: u64, unit: &str, json: bool) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if json || !std::io::stderr().is_terminal() || !std::io::stdout().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(len),
        indicatif::ProgressDrawTarget::hidden(),
    );
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{spinner}} [{{elapsed_precise}}] {{bar:40}} {{pos}}/{{len}} {unit}, ETA {{eta}}"
        ))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    // Shown from ~2 s on: short work stays quiet.
    let b = bar.clone();
    std::thread::spawn(move || {
        std::thread::sleep(std::time::Duration::from_secs(2));
        if !b.is_finished() {
            b.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
    });
    bar
}

/// A spinner with the elapsed time for work whose length is not counted (a plant run),
/// under the same rule as [`progress_bar`].
pub fn spinner(what: &str, json: bool) -> indicatif::ProgressBar {
    let bar = progress_bar(0, "", json);
    if json {
        return bar;
    }
    bar.set_style(
        indicatif::ProgressStyle::with_template("{spinner} [{elapsed_precise}] {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    bar.set_message(what.to_string());
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    bar
}

/// A `--soil` argument: a built-in name or a soil file, which must be a regular file (a
/// FIFO or `/dev/zero` would block or never end).
pub fn soil_arg(name_or_path: &str) -> anyhow::Result<crate::physics::Soil> {
    let p = std::path::Path::new(name_or_path);
    if p.exists() {
        crate::fsio::check_regular_input(p).map_err(|e| anyhow::anyhow!("--soil: {e}"))?;
    }
    Ok(crate::physics::Soil::resolve(name_or_path)?)
}
