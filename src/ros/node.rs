//! The onboard node: a thin tokio shell over [`crate::control::Controller`]. It subscribes
//! `terrain_class` and `wheel_state`, runs the controller, publishes `wheel_reconfig`,
//! `pwm_setpoint` and `/diagnostics`, runs on-demand simulations off the executor
//! (`spawn_blocking`) within their time budget, and publishes zero PWM on SIGINT/SIGTERM.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{anyhow, Context as _};
use ros2_client::{Context, Node, Publisher};
use tokio::sync::mpsc;

use super::clock::NodeClock;
use super::params::NodeConfig;
use super::{dds, qos};
use crate::control::{Controller, Request, SimOutcome, Step};
use crate::error::Error;
use crate::msgs::{
    Clock, DiagnosticArray, DiagnosticStatus, Header, KeyValue, PwmSetpoint, TerrainClass,
    WheelReconfig, WheelState,
};
use crate::table::{CandidateSimulator, OnDemand, OnDemandKey, Table};

/// Counters the shell adds to the controller's.
#[derive(Debug, Default)]
struct ShellStats {
    terrain_malformed: u64,
    wheel_state_malformed: u64,
    publish_errors: u64,
    last_rejection: String,
    last_latency_us: f64,
    max_latency_us: f64,
    rejected_at_last_report: u64,
}

/// The on-demand model for a table: its `model` on its rover.
fn simulator_for(table: &Table) -> Option<Arc<dyn CandidateSimulator + Send>> {
    table.simulator().ok().map(Arc::from)
}

/// `wheel_reconfig`: one latched (reliable, transient-local, keep-last 1) writer for the
/// node's life, made at start so that ROS tools and subscribers see it before the first
/// command.
///
/// RustDDS keeps a transient-local writer's samples until its periodic (6 s) cache clean,
/// which trims to the history depth only what every matched reader has acknowledged; with
/// no reader matched it trims nothing (docs/latched_topic.md). The node therefore keeps its
/// own reader on the topic (the anchor): it acknowledges every command at once, so the
/// writer is never without a reader and its history is back to the last command by the
/// next cache clean whatever the remote readers do. Remote readers match only this writer,
/// so a live one gets each command once.
struct Latched {
    writer: Publisher<WheelReconfig>,
    anchor: rustdds::no_key::DataReaderCdr<WheelReconfig>,
}

impl Latched {
    fn new(context: &Context, node: &mut Node, topic: &rustdds::Topic) -> anyhow::Result<Self> {
        let writer = node
            .create_publisher::<WheelReconfig>(topic, Some(qos::latched()))
            .map_err(|e| anyhow!("publishing wheel_reconfig: {e:?}"))?;
        let dds_qos = rustdds::QosPolicies::from(&qos::latched());
        let anchor = context
            .domain_participant()
            .create_subscriber(&dds_qos)
            .and_then(|s| s.create_datareader_no_key_cdr::<WheelReconfig>(topic, Some(dds_qos)))
            .map_err(|e| anyhow!("wheel_reconfig anchor reader: {e:?}"))?;
        Ok(Latched { writer, anchor })
    }

    fn publish(&self, msg: WheelReconfig) -> anyhow::Result<()> {
        self.writer
            .publish(msg)
            .map_err(|e| anyhow!("publishing wheel_reconfig: {e:?}"))
    }

    /// Empties the anchor's cache (its samples are only acknowledged, never used).
    fn drain(&mut self) {
        while let Ok(Some(_)) = self.anchor.take_next_sample() {}
    }
}

/// Runs the node until SIGINT/SIGTERM.
pub fn run(mut cfg: NodeConfig) -> anyhow::Result<()> {
    // The motor.* parameters left at their defaults take the table's rover's motor.
    let table = cfg.load_table_and_motor().with_context(|| {
        format!(
            "loading the table (parameter table_file = {})",
            cfg.table_origin()
        )
    })?;
    let rt = dds::runtime()?;
    rt.block_on(serve(cfg, Arc::new(table)))
}

async fn serve(cfg: NodeConfig, table: Arc<Table>) -> anyhow::Result<()> {
    use tokio::signal::unix::{signal, SignalKind};
    let mut sigint = signal(SignalKind::interrupt()).context("SIGINT handler")?;
    let mut sigterm = signal(SignalKind::terminate()).context("SIGTERM handler")?;

    let (context, mut node) = dds::participant(cfg.domain_id, &cfg.namespace, &cfg.node_name)?;
    let t = &cfg.topics;
    let terrain_qos = qos::input(cfg.terrain_qos, cfg.qos_depth);
    let wheel_qos = qos::input(cfg.wheel_state_qos, cfg.qos_depth);
    let pwm_qos = qos::input(cfg.pwm_qos, cfg.qos_depth);
    let diag_qos = qos::ros_default(cfg.qos_depth);
    let terrain_topic = dds::topic::<TerrainClass>(&node, &t.terrain_class, &terrain_qos)?;
    let wheel_topic = dds::topic::<WheelState>(&node, &t.wheel_state, &wheel_qos)?;
    let reconfig_topic = dds::topic::<WheelReconfig>(&node, &t.wheel_reconfig, &qos::latched())?;
    let pwm_topic = dds::topic::<PwmSetpoint>(&node, &t.pwm_setpoint, &pwm_qos)?;
    let diag_topic = dds::topic::<DiagnosticArray>(&node, &t.diagnostics, &diag_qos)?;
    let terrain_sub = node
        .create_subscription::<TerrainClass>(&terrain_topic, Some(terrain_qos))
        .map_err(|e| anyhow!("subscribing {}: {e:?}", t.terrain_class))?;
    let wheel_sub = node
        .create_subscription::<WheelState>(&wheel_topic, Some(wheel_qos))
        .map_err(|e| anyhow!("subscribing {}: {e:?}", t.wheel_state))?;
    let pwm_pub = node
        .create_publisher::<PwmSetpoint>(&pwm_topic, Some(pwm_qos))
        .map_err(|e| anyhow!("publishing {}: {e:?}", t.pwm_setpoint))?;
    let diag_pub = node
        .create_publisher::<DiagnosticArray>(&diag_topic, Some(diag_qos))
        .map_err(|e| anyhow!("publishing {}: {e:?}", t.diagnostics))?;
    let mut reconfig_pub = Latched::new(&context, &mut node, &reconfig_topic)?;
    let mut param_rx = super::param_services::spawn(&context, &mut node, &cfg)?;
    let fqn = if cfg.namespace == "/" {
        format!("/{}", cfg.node_name)
    } else {
        format!("{}/{}", cfg.namespace, cfg.node_name)
    };
    super::rosout::start(&mut node, &fqn)?;
    let mut clock = NodeClock::new(cfg.use_sim_time);
    let clock_sub = if cfg.use_sim_time {
        let ct = dds::topic::<Clock>(&node, super::interface::CLOCK.name, &qos::clock())?;
        Some(
            node.create_subscription::<Clock>(&ct, Some(qos::clock()))
                .map_err(|e| anyhow!("subscribing /clock: {e:?}"))?,
        )
    } else {
        None
    };

    let mut diag_tick = tokio::time::interval(Duration::from_secs_f64(cfg.diagnostics_period_s));
    diag_tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    if let Some(cs) = &clock_sub {
        tracing::info!("{fqn}: use_sim_time: waiting for /clock");
        let waiting = || waiting_for_clock(&cfg, &fqn, &table);
        loop {
            tokio::select! {
                r = dds::next(cs) => if let Ok((c, _)) = r {
                    clock.on_clock(&c);
                    break;
                },
                _ = diag_tick.tick() => {
                    if let Err(e) = diag_pub.publish(waiting()) {
                        tracing::warn!("publishing {}: {e:?}", t.diagnostics);
                    }
                }
                _ = sigint.recv() => return Ok(()),
                _ = sigterm.recv() => return Ok(()),
            }
        }
        tracing::info!("{fqn}: /clock at {:.3} s", clock.now_ns() as f64 * 1e-9);
    }

    let mut ctl = Controller::new(cfg.controller.clone(), Arc::clone(&table), clock.now_ns())?;
    let simulator = simulator_for(&table);
    if let (true, Some(sim)) = (cfg.controller.on_demand, &simulator) {
        let started = Instant::now();
        let kept = OnDemand::reserve_memory(sim.as_ref());
        if kept > 0 {
            tracing::info!(
                "{fqn}: {:.0} MB of contact-table memory made ready for on-demand decisions in \
                 {:.0} ms",
                kept as f64 / (1 << 20) as f64,
                started.elapsed().as_secs_f64() * 1e3
            );
        }
    }
    if cfg.controller.motor != table.rover.motor {
        tracing::warn!(
            "{fqn}: the motor.* parameters differ from the motor of the table's rover; the \
             feed-forward uses the parameters"
        );
    }
    let (sim_tx, mut sim_rx) = mpsc::channel::<(OnDemandKey, SimOutcome)>(4);
    let mut shell = ShellStats::default();
    tracing::info!(
        "{fqn} on domain {}: {} → {} ({} cells, model {})",
        cfg.domain_id,
        t.terrain_class,
        t.wheel_reconfig,
        table.cells.len(),
        table.model
    );

    let mut pwm_tick = tokio::time::interval(Duration::from_secs_f64(1.0 / cfg.pwm_rate_hz));
    pwm_tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    // On simulated time the PWM tick is driven by /clock: due every 1/pwm_rate_hz of it.
    let pwm_period_ns = (1e9 / cfg.pwm_rate_hz) as u64;
    let mut next_pwm_ns = clock.now_ns().saturating_add(pwm_period_ns);

    loop {
        // Set when an input arrives: decision latency = controller step + publishing.
        let mut arrived: Option<Instant> = None;
        let step: Step = tokio::select! {
            r = dds::next(&terrain_sub) => match r {
                Ok((msg, _info)) => {
                    arrived = Some(Instant::now());
                    ctl.on_terrain(clock.now_ns(), &msg)
                }
                Err(e) => {
                    shell.terrain_malformed += 1;
                    shell.last_rejection = format!("{}: undecodable message: {e}", t.terrain_class);
                    Step::default()
                }
            },
            r = dds::next(&wheel_sub) => match r {
                Ok((msg, _info)) => {
                    arrived = Some(Instant::now());
                    ctl.on_wheel_state(clock.now_ns(), &msg)
                }
                Err(e) => {
                    shell.wheel_state_malformed += 1;
                    shell.last_rejection = format!("{}: undecodable message: {e}", t.wheel_state);
                    Step::default()
                }
            },
            Some((key, outcome)) = sim_rx.recv() => ctl.on_simulated(clock.now_ns(), &key, outcome),
            Some(next) = param_rx.recv() => {
                if let Err(e) = ctl.set_params(next.controller) {
                    tracing::warn!("parameter set not applied: {e}");
                }
                Step::default()
            }
            _ = pwm_tick.tick(), if !clock.simulated() => {
                reconfig_pub.drain();
                ctl.tick(clock.now_ns())
            }
            r = next_clock(&clock_sub) => match r {
                Ok((c, _)) => {
                    let now = clock.on_clock(&c);
                    // A /clock that jumped back (a replayed bag looping) restarts the tick.
                    let back = next_pwm_ns > now.saturating_add(2 * pwm_period_ns);
                    if now >= next_pwm_ns || back {
                        // Skip missed ticks rather than burst (a /clock jump forward).
                        next_pwm_ns = if back {
                            now.saturating_add(pwm_period_ns)
                        } else {
                            next_pwm_ns.saturating_add(pwm_period_ns).max(now)
                        };
                        reconfig_pub.drain();
                        ctl.tick(now)
                    } else {
                        Step::default()
                    }
                }
                Err(e) => {
                    shell.last_rejection = format!("/clock: undecodable message: {e}");
                    Step::default()
                }
            },
            _ = diag_tick.tick() => {
                let d = diagnostics(&ctl, &mut shell, &table, &cfg, &fqn, clock.now_ns());
                if let Err(e) = diag_pub.publish(d) {
                    shell.publish_errors += 1;
                    tracing::warn!("publishing {}: {e:?}", t.diagnostics);
                }
                Step::default()
            }
            _ = sigint.recv() => break,
            _ = sigterm.recv() => break,
        };
        let decided = step.reconfig.is_some();
        handle(
            &reconfig_pub,
            &pwm_pub,
            step,
            &mut shell,
            &simulator,
            &table,
            &sim_tx,
            cfg.simulation_budget_s,
            &t.wheel_reconfig,
        );
        if let (true, Some(t)) = (decided, arrived) {
            let us = t.elapsed().as_secs_f64() * 1e6;
            shell.last_latency_us = us;
            shell.max_latency_us = shell.max_latency_us.max(us);
        }
    }
    // Shutdown: zero PWM first, give reliable delivery a moment, then leave.
    let zero = ctl.stop(clock.now_ns());
    if let Err(e) = pwm_pub.publish(zero) {
        tracing::warn!("publishing zero PWM on {}: {e:?}", t.pwm_setpoint);
    }
    tokio::time::sleep(Duration::from_millis(300)).await;
    tracing::info!("{fqn}: stopped with zero PWM");
    // Let the last lines reach /rosout's reliable readers.
    tokio::time::sleep(Duration::from_millis(100)).await;
    super::rosout::stop();
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn handle(
    reconfig_pub: &Latched,
    pwm_pub: &Publisher<PwmSetpoint>,
    step: Step,
    shell: &mut ShellStats,
    simulator: &Option<Arc<dyn CandidateSimulator + Send>>,
    table: &Arc<Table>,
    sim_tx: &mpsc::Sender<(OnDemandKey, SimOutcome)>,
    budget_s: f64,
    reconfig_topic: &str,
) {
    if let Some(r) = step.rejected {
        shell.last_rejection = format!("{}: {}", r.topic, r.reason);
        tracing::debug!("rejected {}: {}", r.topic, r.reason);
    }
    // The last check before the command leaves (crate::control::guard).
    if let Some(r) = step.reconfig.and_then(|r| {
        crate::control::safe_command(&r, &table.rover.actuator)
            .map_err(|why| tracing::warn!("{reconfig_topic}: not published, wheels hold: {why}"))
            .ok()
    }) {
        tracing::info!(
            "wheel_reconfig r = {:.3} m source {} ({})",
            r.radius_m.first().copied().unwrap_or(0.0),
            r.source,
            r.reason
        );
        if let Err(e) = reconfig_pub.publish(r) {
            shell.publish_errors += 1;
            tracing::warn!("{reconfig_topic}: {e:#}");
        }
    }
    if let Some(p) = step.pwm {
        if let Err(e) = pwm_pub.publish(p) {
            shell.publish_errors += 1;
            tracing::warn!("publishing pwm_setpoint: {e:?}");
        }
    }
    for req in step.requests {
        let Request::Simulate { key, soil, terrain } = req;
        let tx = sim_tx.clone();
        let Some(sim) = simulator.clone() else {
            let why = format!("no on-demand model for table model '{}'", table.model);
            // The channel holds 4; one request is outstanding at a time.
            let _ = tx.try_send((key, SimOutcome::Failed(why)));
            continue;
        };
        let table = Arc::clone(table);
        let cancel = Arc::new(AtomicBool::new(false));
        let flag = Arc::clone(&cancel);
        tokio::spawn(async move {
            tokio::time::sleep(Duration::from_secs_f64(budget_s)).await;
            flag.store(true, Ordering::Relaxed);
        });
        let work = tokio::task::spawn_blocking(move || {
            let stop = || cancel.load(Ordering::Relaxed);
            match OnDemand::decide(
                sim.as_ref(),
                &table.grid,
                &table.candidates,
                &soil,
                terrain,
                &stop,
            ) {
                Ok(_) if stop() => SimOutcome::TimedOut,
                Ok(cell) => SimOutcome::Done(cell),
                Err(Error::Cancelled(_)) => SimOutcome::TimedOut,
                Err(e) => SimOutcome::Failed(e.to_string()),
            }
        });
        // Always answer the controller, even if the simulation task dies.
        tokio::spawn(async move {
            let outcome = work
                .await
                .unwrap_or_else(|e| SimOutcome::Failed(format!("simulation task failed: {e}")));
            let _ = tx.send((key, outcome)).await;
        });
    }
}

/// The next `/clock` sample, or never without a `/clock` subscription.
async fn next_clock(
    sub: &Option<ros2_client::Subscription<Clock>>,
) -> ros2_client::ReadResult<(Clock, ros2_client::MessageInfo)> {
    match sub {
        Some(s) => dds::next(s).await,
        None => std::future::pending().await,
    }
}

/// `/diagnostics` while `use_sim_time` waits for the first `/clock` (stamped 0: there is no
/// time yet).
fn waiting_for_clock(cfg: &NodeConfig, fqn: &str, table: &Table) -> DiagnosticArray {
    DiagnosticArray {
        header: Header::at(0, cfg.controller.frame_id.clone()),
        status: vec![DiagnosticStatus {
            level: DiagnosticStatus::WARN,
            name: format!("{}: controller", cfg.node_name),
            message: "waiting for /clock (use_sim_time is true)".into(),
            hardware_id: fqn.to_string(),
            values: vec![
                kv("use_sim_time", true),
                kv("table.file", cfg.table_file.display()),
                kv("table.fingerprint", &table.fingerprint),
            ],
        }],
    }
}

fn kv(key: &str, value: impl ToString) -> KeyValue {
    KeyValue {
        key: key.into(),
        value: value.to_string(),
    }
}

fn source_name(s: u8) -> &'static str {
    match s {
        WheelReconfig::TABLE => "TABLE",
        WheelReconfig::SIMULATED => "SIMULATED",
        WheelReconfig::FALLBACK => "FALLBACK",
        _ => "HOLD",
    }
}

fn diagnostics(
    ctl: &Controller,
    shell: &mut ShellStats,
    table: &Table,
    cfg: &NodeConfig,
    fqn: &str,
    now: u64,
) -> DiagnosticArray {
    let s = ctl.stats();
    let rejected = s.terrain_rejected
        + s.wheel_state_rejected
        + shell.terrain_malformed
        + shell.wheel_state_malformed;
    let mut values = vec![
        kv("terrain_class.accepted", s.terrain_accepted),
        kv(
            "terrain_class.rejected",
            s.terrain_rejected + shell.terrain_malformed,
        ),
        kv("terrain_class.malformed", shell.terrain_malformed),
        kv("terrain_class.low_confidence", s.terrain_low_confidence),
        kv("wheel_state.accepted", s.wheel_state_accepted),
        kv(
            "wheel_state.rejected",
            s.wheel_state_rejected + shell.wheel_state_malformed,
        ),
        kv("wheel_state.malformed", shell.wheel_state_malformed),
        kv("reconfigurations", s.reconfigurations),
        kv("simulations.requested", s.simulations_requested),
        kv("simulations.done", s.simulations_done),
        kv("simulations.failed", s.simulations_failed),
        kv("simulations.cached", ctl.cached()),
        kv("fallbacks", s.fallbacks),
        kv("publish_errors", shell.publish_errors),
        kv("table.file", cfg.table_file.display()),
        kv("table.fingerprint", &table.fingerprint),
        kv("table.model", &table.model),
        kv("use_sim_time", cfg.use_sim_time),
        kv("last_rejection", &shell.last_rejection),
        kv(
            "last_decision.latency_us",
            format!("{:.1}", shell.last_latency_us),
        ),
        kv(
            "max_decision.latency_us",
            format!("{:.1}", shell.max_latency_us),
        ),
    ];
    let mut level = DiagnosticStatus::OK;
    let mut message = "running".to_string();
    if let Some(d) = ctl.last_decision() {
        values.extend([
            kv("last_decision.terrain_key", &d.terrain_key),
            kv("last_decision.source", source_name(d.source)),
            kv("last_decision.radius_m", format!("{:.4}", d.radius_m)),
            kv("last_decision.reason", &d.reason),
            kv(
                "last_decision.age_s",
                format!("{:.2}", now.saturating_sub(d.at_ns) as f64 * 1e-9),
            ),
        ]);
        message = format!("{} {}", source_name(d.source), d.terrain_key);
        if d.source == WheelReconfig::HOLD {
            level = DiagnosticStatus::WARN;
            message = d.reason.clone();
        }
    }
    if rejected > shell.rejected_at_last_report {
        level = level.max(DiagnosticStatus::WARN);
        message = format!(
            "{} rejected input message(s) since the last report; last: {}",
            rejected - shell.rejected_at_last_report,
            shell.last_rejection
        );
    }
    shell.rejected_at_last_report = rejected;
    DiagnosticArray {
        header: Header::at(now, cfg.controller.frame_id.clone()),
        status: vec![DiagnosticStatus {
            level,
            name: format!("{}: controller", cfg.node_name),
            message,
            hardware_id: fqn.to_string(),
            values,
        }],
    }
}
