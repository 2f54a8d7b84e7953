//! The replay engine: the controller and the plant stepped on the bag's log time (the
//! module doc of [`crate::replay`]). Inputs come from the shell ([`super::run`]); events run
//! in the order of [`Schedule`]; the ground follows the terrain stream ([`super::ground`]);
//! recorded messages are compared in [`super::recorded`]; outputs leave through an
//! [`Emit`] sink; [`Engine::finish`] assembles the report.

use std::collections::{BTreeMap, HashMap, VecDeque};
use std::sync::Arc;

use super::ground::{ground_soil, Ground, GroundSpec};
use super::output::{Emit, Output, Plots};
use super::recorded::{source_name, Comparisons, Recorded, Simulated};
use super::report::*;
use super::schedule::{Event, Schedule};
use super::wheel_watch::RecordedWatch;
use super::ReplayConfig;
use crate::control::{Controller, Request, SimOutcome, Step};
use crate::error::Result;
use crate::msgs::{PwmSetpoint, TerrainClass, Validate, WheelReconfig, WheelState};
use crate::physics::Soil;
use crate::plant::io::{self, WheelMap};
use crate::plant::{ActuatorStatus, Drive, Plant, Setup, Start, StuckDetector};
use crate::table::{CandidateSimulator, OnDemand, OnDemandKey, Table, TerrainKind};

/// Most on-demand answers remembered.
const MEMO_SIZE: usize = 256;
/// More on-demand simulations than this in one replay are reported (each costs a plant run).
const MANY_SIMULATIONS: u64 = 50;
/// Most reconfigurations listed in the report.
const MAX_LISTED: usize = 10_000;

/// The replay engine: controller, plant, ground and the report being accumulated.
pub struct Engine {
    cfg: ReplayConfig,
    table: Arc<Table>,
    sim: Box<dyn CandidateSimulator>,
    controller: Controller,
    wheels: WheelMap,
    /// The simulated wheel_state, rebuilt in place at each publication.
    sim_wheel_state: WheelState,
    plant: Option<Plant>,
    ground: Option<Ground>,
    bag_start_ns: u64,
    now_ns: u64,
    schedule: Schedule,
    initial_radius_m: f64,
    /// Latest commanded (non-HOLD) decision: radius, width, source.
    commanded: Option<(f64, f64, u8)>,
    last_pwm: Option<PwmSetpoint>,
    cg_y0: Option<f64>,
    // Report accumulators.
    terrain_messages: u64,
    reconfig_count: u64,
    reconfigs: Vec<Reconfiguration>,
    config_time: BTreeMap<i64, (f64, f64, f64)>,
    moving_s: f64,
    stuck: Vec<StuckEvent>,
    stuck_rule: StuckDetector,
    stuck_open: Option<(f64, String)>,
    rejections: Vec<String>,
    /// Recorded messages waiting for the events at their time, and their comparisons.
    recorded: Comparisons,
    warnings: Vec<String>,
    plots: Plots,
    /// When and why the plant stopped (tip-over, divergence).
    plant_stopped: Option<(f64, String)>,
    /// On-demand answers given so far (bounded).
    sim_memo: HashMap<OnDemandKey, SimOutcome>,
    /// On-demand simulations actually run (memo misses).
    sims_run: u64,
}

/// What a finished replay produced.
pub struct Finished {
    pub report: ReplayReport,
    pub plots: Plots,
}

impl Engine {
    /// An engine whose bag starts at `bag_start_ns`; the controller starts then too.
    pub fn new(
        cfg: ReplayConfig,
        table: Arc<Table>,
        sim: Box<dyn CandidateSimulator>,
        bag_start_ns: u64,
        window_start_ns: u64,
    ) -> Result<Engine> {
        cfg.validate()?;
        table.check_rover(&cfg.rover)?;
        let sim: Box<dyn CandidateSimulator> = match sim.rover() {
            Some(_) => table.simulator()?,
            None => sim,
        };
        let controller = Controller::new(cfg.params.clone(), table.clone(), window_start_ns)?;
        let wheels = WheelMap::new("wheel_names", &cfg.params.wheel_names)?;
        let schedule = Schedule::new(&cfg, window_start_ns);
        let initial_radius_m = cfg.initial_radius_m;
        Ok(Engine {
            table,
            sim,
            controller,
            wheels,
            sim_wheel_state: WheelState::default(),
            plant: None,
            ground: None,
            bag_start_ns,
            now_ns: window_start_ns,
            schedule,
            initial_radius_m,
            commanded: None,
            last_pwm: None,
            cg_y0: None,
            terrain_messages: 0,
            reconfig_count: 0,
            reconfigs: Vec::new(),
            config_time: BTreeMap::new(),
            moving_s: 0.0,
            stuck: Vec::new(),
            stuck_rule: StuckDetector::new(),
            stuck_open: None,
            rejections: Vec::new(),
            recorded: Comparisons::new(RecordedWatch::new(cfg.use_recorded_wheel_state.then_some(
                (
                    cfg.rover.actuator.rate_mps,
                    cfg.rover.actuator.radius_max_m - cfg.rover.actuator.radius_min_m,
                ),
            ))),
            warnings: Vec::new(),
            plots: Plots::new(),
            plant_stopped: None,
            sim_memo: HashMap::new(),
            sims_run: 0,
            cfg,
        })
    }

    fn secs(&self, ns: u64) -> f64 {
        ns.saturating_sub(self.bag_start_ns) as f64 * 1e-9
    }

    /// Runs every event due before `t_ns`, in time order ([`Schedule`]); inputs at `t_ns`
    /// come next, then the events at `t_ns`. Recorded messages are compared with the replay
    /// once every event at their time has run.
    pub fn advance_to(&mut self, t_ns: u64, out: &mut dyn Emit) -> Result<()> {
        loop {
            let (next, ev) = self.schedule.next();
            self.flush_pending(next.min(t_ns));
            if next >= t_ns || next == u64::MAX {
                break;
            }
            self.now_ns = next;
            self.schedule.advance(ev);
            match ev {
                Event::Step => self.step_plant()?,
                Event::WheelState => self.publish_wheel_state(out)?,
                Event::PlantState => self.publish_plant_state(out)?,
                Event::Tick => {
                    let s = self.controller.tick(next);
                    self.handle(s, out)?;
                }
            }
        }
        self.now_ns = self.now_ns.max(t_ns);
        Ok(())
    }

    /// Compares the recorded messages stamped before `before_ns`.
    fn flush_pending(&mut self, before_ns: u64) {
        while let Some((t_ns, p, topic)) = self.recorded.pop_before(before_ns) {
            let t = self.secs(t_ns);
            match p {
                Recorded::WheelState(m) => {
                    let sim = self.plant.as_ref().map(|p| Simulated {
                        wheels: &self.wheels,
                        state: p.state(),
                    });
                    self.recorded.wheel_state(t, &m, &topic, sim.as_ref());
                    self.recorded.recycle(m);
                }
                Recorded::Reconfig(m) => self.recorded.reconfig(t, &m, &topic, self.commanded),
                Recorded::Pwm(m) => self.recorded.pwm(&m, &topic, self.last_pwm.as_ref()),
            }
        }
    }

    fn step_plant(&mut self) -> Result<()> {
        let t = self.secs(self.now_ns);
        let Some(plant) = self.plant.as_mut() else {
            return Ok(());
        };
        if let Err(e) = plant.step() {
            // The plant cannot go on (tip-over, divergence): the replay goes on without it
            // and the report says where and why.
            let why = e.to_string();
            self.close_stuck(t, t, format!("plant stopped: {why}"));
            self.plant_stopped = Some((t, why));
            self.schedule.plant_stopped();
            return Ok(());
        }
        let st = plant.state();
        self.schedule.stepped();
        let dt = self.cfg.dt_s;
        if st.actuator == ActuatorStatus::Moving {
            self.moving_s += dt;
        } else {
            let key = (st.radius_m * 1e4).round() as i64;
            let e = self
                .config_time
                .entry(key)
                .or_insert((st.radius_m, st.width_m, 0.0));
            e.2 += dt;
        }
        // Stuck detection: the plant's rule (`plant::StuckDetector`).
        let now = self
            .stuck_rule
            .update(t, &plant.duty(), st.pivot_b_m[0], &st.wheels);
        match (now, self.stuck_open.take()) {
            (Some(_), Some(open)) => self.stuck_open = Some(open),
            (Some((since, why)), None) => self.stuck_open = Some((since, why.to_string())),
            (None, Some((since, why))) => self.close_stuck(since, t, why),
            (None, None) => {}
        }
        Ok(())
    }

    fn close_stuck(&mut self, since: f64, end: f64, reason: String) {
        if self.stuck.len() < MAX_LISTED {
            self.stuck.push(StuckEvent {
                start_s: since,
                end_s: end,
                duration_s: end - since,
                reason,
            });
        }
    }

    /// Publishes the simulated WheelState of every configured wheel from the plant (the
    /// adapter's builder, into the engine's buffer).
    fn publish_wheel_state(&mut self, out: &mut dyn Emit) -> Result<()> {
        let Some(plant) = self.plant.as_ref() else {
            return Ok(());
        };
        self.wheels.fill_wheel_state(
            plant.state(),
            self.now_ns,
            &self.cfg.params.frame_id,
            &mut self.sim_wheel_state,
        );
        if !self.cfg.use_recorded_wheel_state {
            let s = self
                .controller
                .on_wheel_state(self.now_ns, &self.sim_wheel_state);
            self.handle(s, out)?;
        }
        out.emit(self.now_ns, Output::WheelState(&self.sim_wheel_state))
    }

    fn publish_plant_state(&mut self, out: &mut dyn Emit) -> Result<()> {
        let (Some(plant), Some(ground)) = (self.plant.as_ref(), self.ground.as_ref()) else {
            return Ok(());
        };
        let st = plant.state();
        let t = self.secs(self.now_ns);
        let w = &st.wheels;
        // Only the output bag reads the message.
        let msg = out.wants_messages().then(|| {
            io::plant_state(
                plant,
                &|x| ground.height(x),
                self.now_ns,
                &self.cfg.params.frame_id,
            )
        });
        let p = &mut self.plots;
        if let Some(f) = w.get(2) {
            p.ground.push(f.centre_m[0], ground.height(f.centre_m[0]));
        }
        for (i, wh) in w.iter().enumerate() {
            if let (Some(c), Some(s)) = (p.wheel_centres.get_mut(i), p.slip.get_mut(i)) {
                c.push(wh.centre_m[0], wh.centre_m[1]);
                s.push(t, wh.slip);
            }
        }
        p.radius.push(t, st.radius_m);
        p.width.push(t, st.width_m);
        p.power.push(t, st.power_w);
        match &msg {
            Some(m) => out.emit(self.now_ns, Output::PlantState(m)),
            None => Ok(()),
        }
    }

    /// Handles a controller step: commands to the plant, outputs to the bag, requests run
    /// synchronously (their results may produce further steps).
    fn handle(&mut self, step: Step, out: &mut dyn Emit) -> Result<()> {
        // Steps in order: this one, then those its requests produce (queued only then).
        let mut queue = VecDeque::new();
        let mut first = Some(step);
        let mut rounds = 0;
        while let Some(step) = first.take().or_else(|| queue.pop_front()) {
            rounds += 1;
            if rounds > 16 {
                self.warn("controller kept requesting simulations; stopped after 16 rounds");
                break;
            }
            if let Some(r) = step.rejected {
                if self.rejections.len() < 20 {
                    let t = self.secs(self.now_ns);
                    self.rejections
                        .push(format!("{} at {t:.3} s: {}", r.topic, r.reason));
                }
            }
            // The last check before a command leaves (crate::control::guard).
            let guarded = step
                .reconfig
                .map(|rc| crate::control::safe_command(&rc, &self.cfg.rover.actuator));
            if let Some(Err(why)) = &guarded {
                let msg = format!("wheel command not published, wheels hold: {why}");
                self.warn(&msg);
            }
            if let Some(Ok(rc)) = guarded {
                self.on_reconfig(&rc);
                out.emit(self.now_ns, Output::WheelReconfig(&rc))?;
            }
            if let Some(pwm) = step.pwm {
                self.apply_pwm(&pwm);
                out.emit(self.now_ns, Output::PwmSetpoint(&pwm))?;
                self.last_pwm = Some(pwm);
            }
            for req in step.requests {
                let Request::Simulate { key, soil, terrain } = req;
                let outcome = self.simulate(&key, &soil, terrain);
                queue.push_back(self.controller.on_simulated(self.now_ns, &key, outcome));
            }
        }
        Ok(())
    }

    /// Runs an on-demand request synchronously (memoised: same key, same answer), as the
    /// node runs it off its executor; a cell in which every candidate gets stuck makes the
    /// controller hold, as on the rover.
    fn simulate(&mut self, key: &OnDemandKey, soil: &Soil, terrain: TerrainKind) -> SimOutcome {
        if let Some(o) = self.sim_memo.get(key) {
            return o.clone();
        }
        let t = &self.table;
        let outcome = match OnDemand::decide(
            self.sim.as_ref(),
            &t.grid,
            &t.candidates,
            soil,
            terrain,
            &|| false,
        ) {
            Ok(cell) => SimOutcome::Done(cell),
            Err(e) => SimOutcome::Failed(e.to_string()),
        };
        self.sims_run += 1;
        if self.sim_memo.len() >= MEMO_SIZE {
            self.sim_memo.clear();
        }
        self.sim_memo.insert(key.clone(), outcome.clone());
        outcome
    }

    fn on_reconfig(&mut self, rc: &WheelReconfig) {
        if rc.source == WheelReconfig::HOLD {
            return;
        }
        let (Some(&r), Some(&w)) = (rc.radius_m.first(), rc.width_m.first()) else {
            return;
        };
        let from = self.commanded;
        self.reconfig_count += 1;
        if self.reconfigs.len() < MAX_LISTED {
            self.reconfigs.push(Reconfiguration {
                time_s: self.secs(self.now_ns),
                from_radius_m: from.map(|f| f.0),
                to_radius_m: r,
                from_width_m: from.map(|f| f.1),
                to_width_m: w,
                source: source_name(rc.source),
                terrain_key: rc.terrain_key.clone(),
                reason: rc.reason.clone(),
            });
        }
        self.commanded = Some((r, w, rc.source));
        let t = self.secs(self.now_ns);
        self.recorded.watch.command(t, r);
        if let Some(p) = self.plant.as_mut() {
            if let Err(e) = p.command_wheel(r) {
                let msg = format!("wheel command {r} m refused by the plant: {e}");
                self.warn(&msg);
            }
        } else {
            self.initial_radius_m = r;
        }
    }

    /// Applies a PWM setpoint by the adapter's duty rule ([`WheelMap::duties`]); a refused
    /// one leaves the duties and is reported.
    fn apply_pwm(&mut self, pwm: &PwmSetpoint) {
        let Some(p) = self.plant.as_mut() else {
            return;
        };
        let applied = self
            .wheels
            .duties(pwm, p.duty())
            .and_then(|d| p.set_duty(d).map_err(|e| e.to_string()));
        if let Err(e) = applied {
            let msg = format!("PWM setpoint refused by the plant: {e}");
            self.warn(&msg);
        }
    }

    fn warn(&mut self, msg: &str) {
        if self.warnings.len() < 100 && !self.warnings.iter().any(|w| w == msg) {
            self.warnings.push(msg.to_string());
        }
    }

    /// A recorded terrain message at `t_ns` (call [`Engine::advance_to`] first).
    pub fn on_terrain(&mut self, t_ns: u64, msg: &TerrainClass, out: &mut dyn Emit) -> Result<()> {
        self.terrain_messages += 1;
        self.apply_ground(msg)?;
        let s = self.controller.on_terrain(t_ns, msg);
        self.handle(s, out)
    }

    fn apply_ground(&mut self, msg: &TerrainClass) -> Result<()> {
        // Invalid or low-confidence messages do not change the ground (as they do not
        // change the controller's decision).
        if msg.validate().is_err()
            || f64::from(msg.confidence) < self.cfg.params.confidence_threshold
        {
            return Ok(());
        }
        let Some(soil) = ground_soil(msg, &self.table) else {
            let m = format!(
                "terrain_class soil '{}' is neither known nor estimated: the ground keeps its soil",
                msg.soil
            );
            self.warn(&m);
            match self.ground.as_ref() {
                Some(g) => {
                    let soil = g.current().soil.clone();
                    return self.lay(GroundSpec {
                        soil,
                        slope_deg: msg.slope_deg,
                        obstacle_height_m: msg.obstacle_height_m.max(0.0),
                    });
                }
                None => return Ok(()),
            }
        };
        self.lay(GroundSpec {
            soil,
            slope_deg: msg.slope_deg.clamp(-45.0, 45.0),
            obstacle_height_m: msg.obstacle_height_m.clamp(0.0, 1.0),
        })
    }

    fn lay(&mut self, spec: GroundSpec) -> Result<()> {
        match (self.plant.as_mut(), self.ground.as_mut()) {
            (Some(plant), Some(ground)) => {
                let st = plant.state();
                let r = st.radius_m;
                let (rear, front) = (st.wheels[0].centre_m[0], st.wheels[2].centre_m[0]);
                // The spec last applied changes nothing ([`Ground::apply`]).
                if *ground.current() == spec {
                    return Ok(());
                }
                let mut next = ground.clone();
                if !next.apply(&spec, rear, front + 0.5 * r) {
                    return Ok(());
                }
                match next.terrain().and_then(|t| plant.set_terrain(t)) {
                    Ok(()) => *ground = next,
                    Err(e) => {
                        let m = format!(
                            "terrain {} / {}° / {} m not applied to the plant: {e}",
                            spec.soil.name, spec.slope_deg, spec.obstacle_height_m
                        );
                        self.warn(&m);
                    }
                }
                Ok(())
            }
            _ => self.start_plant(spec),
        }
    }

    /// Starts the plant at rest on the first known ground.
    fn start_plant(&mut self, spec: GroundSpec) -> Result<()> {
        let wheels = self
            .cfg
            .rover
            .geometry
            .mass_model(&self.cfg.rover.masses)?
            .wheels_m;
        let r = self
            .cfg
            .rover
            .actuator
            .check_radius("initial wheel radius_m", self.initial_radius_m)?;
        let ground = Ground::new(spec, wheels[0][0], wheels[2][0] + 0.5 * r);
        let setup = Setup {
            radius_m: r,
            width_m: None,
            dt_s: self.cfg.dt_s,
            start: Start::Rest,
            drive: Drive::Duty(0.0),
        };
        let plant = Plant::with_contact(
            self.cfg.rover.clone(),
            ground.terrain()?,
            setup,
            self.cfg.contact,
        )?;
        self.cg_y0 = Some(plant.state().cg_m[1]);
        self.plant = Some(plant);
        self.ground = Some(ground);
        self.schedule.plant_started(self.now_ns);
        if let Some(pwm) = self.last_pwm.clone() {
            self.apply_pwm(&pwm);
        }
        Ok(())
    }

    /// A recorded wheel_state: fed to the controller (when so configured) and compared with
    /// the simulated plant.
    pub fn on_recorded_wheel_state(
        &mut self,
        t_ns: u64,
        msg: &WheelState,
        topic: &str,
        out: &mut dyn Emit,
    ) -> Result<()> {
        if self.plant.is_none() {
            if let Some(r) = msg.radius_m.first().filter(|r| r.is_finite()) {
                self.initial_radius_m = *r;
            }
        }
        self.recorded.push_wheel_state(t_ns, msg, topic);
        if self.cfg.use_recorded_wheel_state {
            let s = self.controller.on_wheel_state(t_ns, msg);
            self.handle(s, out)?;
        }
        Ok(())
    }

    /// A recorded wheel_reconfig, compared with the replay's commanded decision.
    pub fn on_recorded_reconfig(&mut self, t_ns: u64, msg: &WheelReconfig, topic: &str) {
        self.recorded
            .push(t_ns, Recorded::Reconfig(Box::new(msg.clone())), topic);
    }

    /// A recorded pwm_setpoint, compared wheel by wheel with the replay's latest one.
    pub fn on_recorded_pwm(&mut self, t_ns: u64, msg: &PwmSetpoint, topic: &str) {
        self.recorded
            .push(t_ns, Recorded::Pwm(Box::new(msg.clone())), topic);
    }

    /// Finishes at `end_ns` (events up to it are run) and builds the report.
    pub fn finish(mut self, end_ns: u64, out: &mut dyn Emit) -> Result<Finished> {
        self.advance_to(end_ns.saturating_add(1), out)?;
        if self.sims_run > MANY_SIMULATIONS {
            let msg = format!(
                "{} on-demand simulations ran (distinct estimated soils or terrains outside the \
                 table): they dominate the replay's time, as they would load the rover; \
                 consider adding those soils to the table grid",
                self.sims_run
            );
            self.warn(&msg);
        }
        self.flush_pending(u64::MAX);
        if let Some((since, why)) = self.stuck_open.take() {
            let t = self.secs(self.now_ns);
            self.close_stuck(since, t, why);
        }
        let comparisons = std::mem::replace(
            &mut self.recorded,
            Comparisons::new(RecordedWatch::new(None)),
        );
        let (recorded, divergences) = comparisons.finish();
        for w in &divergences {
            self.warn(w);
        }
        let stats = self.controller.stats().clone();
        let (metrics, mass, cg_gain, g) = match &self.plant {
            Some(p) => (
                Some(p.metrics()),
                p.mass_model().total_kg,
                p.state().cg_m[1] - self.cg_y0.unwrap_or(p.state().cg_m[1]),
                self.cfg.rover.gravity_mps2,
            ),
            None => (None, 0.0, 0.0, self.cfg.rover.gravity_mps2),
        };
        let mean = |a: &[f64; 3]| a.iter().sum::<f64>() / 3.0;
        let max = |a: &[f64; 3]| a.iter().copied().fold(0.0, f64::max);
        let report = ReplayReport {
            bag: String::new(),
            output_bag: None,
            terrain_topic: String::new(),
            terrain_topic_found: true,
            terrain_messages: self.terrain_messages,
            wheel_state_source: if self.cfg.use_recorded_wheel_state {
                "recorded".into()
            } else {
                "simulated".into()
            },
            start_s: 0.0,
            end_s: self.secs(end_ns),
            simulated_s: metrics.as_ref().map_or(0.0, |m| m.duration_s),
            plant_dt_s: self.cfg.dt_s,
            energy_j: metrics.as_ref().map_or(0.0, |m| m.energy_j),
            mean_power_w: metrics.as_ref().map_or(0.0, |m| m.mean_power_w),
            mean_slip: metrics.as_ref().map_or(0.0, |m| mean(&m.mean_slip)),
            max_slip: metrics.as_ref().map_or(0.0, |m| max(&m.max_slip)),
            mean_egp_pa: metrics.as_ref().map_or(0.0, |m| m.mean_egp_pa),
            distance_m: metrics.as_ref().map_or(0.0, |m| m.distance_m),
            cg_height_gain_m: cg_gain,
            rover_mass_kg: mass,
            gravity_work_j: mass * g * cg_gain,
            reconfiguration_count: self.reconfig_count,
            reconfigurations: self.reconfigs,
            time_per_configuration: self
                .config_time
                .values()
                .map(|&(r, w, t)| ConfigurationTime {
                    radius_m: r,
                    width_m: w,
                    time_s: t,
                })
                .collect(),
            actuator_moving_s: self.moving_s,
            plant_stopped_at_s: self.plant_stopped.as_ref().map(|p| p.0),
            plant_stopped_reason: self.plant_stopped.map(|p| p.1),
            stuck_events: self.stuck,
            controller: ControllerReport {
                terrain_accepted: stats.terrain_accepted,
                terrain_rejected: stats.terrain_rejected,
                terrain_low_confidence: stats.terrain_low_confidence,
                wheel_state_accepted: stats.wheel_state_accepted,
                wheel_state_rejected: stats.wheel_state_rejected,
                simulations_requested: stats.simulations_requested,
                simulations_done: stats.simulations_done,
                simulations_failed: stats.simulations_failed,
                fallbacks: stats.fallbacks,
                rejections: self.rejections,
            },
            recorded,
            channels: Vec::new(),
            messages_read: 0,
            messages_written: 0,
            warnings: self.warnings,
        };
        Ok(Finished {
            report,
            plots: self.plots,
        })
    }
}
