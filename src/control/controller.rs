//! The controller step: terrain → wheel geometry decision (look-up, on-demand
//! simulation as an explicit request, fallback), debounce/confidence/hysteresis, actuator
//! busy/fault handling, stale-input safety and PWM (feed-forward + PI trim).
//!
//! Every entry point takes the time `now_ns` from the caller and returns a [`Step`]; the
//! controller reads no clock, spawns nothing and does no I/O, so a replay of the same inputs
//! gives the same outputs.

use std::collections::{HashMap, VecDeque};
use std::sync::Arc;

use super::decide::TableDecision;
use super::params::{ControllerParams, StaleAction};
use super::pi::PiTrim;
use crate::error::Result;
use crate::msgs::{Header, PwmSetpoint, TerrainClass, Validate, WheelReconfig, WheelState};
use crate::physics::contact::rigid_equilibrium;
use crate::physics::{Soil, Wheel};
use crate::table::{Candidate, Cell, Metrics, OnDemand, OnDemandKey, Query, Table, TerrainKind};

/// Work the controller asks its shell to do.
#[derive(Debug, Clone, PartialEq)]
pub enum Request {
    /// Simulate every table candidate on this soil and terrain
    /// ([`crate::table::OnDemand::decide`]) and report back with
    /// [`Controller::on_simulated`].
    Simulate {
        key: OnDemandKey,
        soil: Soil,
        terrain: TerrainKind,
    },
}

/// How an on-demand simulation ended.
#[derive(Debug, Clone, PartialEq)]
pub enum SimOutcome {
    Done(Cell),
    Failed(String),
    TimedOut,
}

/// A message the controller refused, with the field or rule at fault.
#[derive(Debug, Clone, PartialEq)]
pub struct Rejection {
    pub topic: &'static str,
    pub reason: String,
}

/// What one call produced.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Step {
    pub reconfig: Option<WheelReconfig>,
    pub pwm: Option<PwmSetpoint>,
    pub requests: Vec<Request>,
    pub rejected: Option<Rejection>,
}

/// The commanded wheel geometry and what it expects.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    pub candidate: Candidate,
    /// `soil/terrain` of the cell it came from.
    pub terrain_key: String,
    /// Table cell index (for the look-up hysteresis), if it came from the table.
    pub table_cell: Option<usize>,
    pub source: u8,
    pub metrics: Metrics,
    /// Expected wheel load torque at the expected slip, N·m.
    pub torque_nm: f64,
    /// Angular speed for the target ground speed at the expected slip, rad/s.
    pub omega_rad_s: f64,
    pub reason: String,
}

/// The last decision, for diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    pub at_ns: u64,
    pub terrain_key: String,
    pub source: u8,
    pub radius_m: f64,
    pub reason: String,
}

/// Counters for `/diagnostics`.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Stats {
    pub terrain_accepted: u64,
    pub terrain_rejected: u64,
    pub terrain_low_confidence: u64,
    pub wheel_state_accepted: u64,
    pub wheel_state_rejected: u64,
    pub reconfigurations: u64,
    pub simulations_requested: u64,
    pub simulations_done: u64,
    pub simulations_failed: u64,
    pub fallbacks: u64,
}

/// A proposed target waiting out the dwell time.
#[derive(Debug, Clone, PartialEq)]
struct Proposal {
    target: Target,
    since_ns: u64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct WheelMeasure {
    radius_m: f64,
    width_m: f64,
    omega_rad_s: f64,
    status: u8,
}

/// Why the controller is holding, if it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Hold {
    None,
    Fault,
    StaleTerrain,
    StaleWheelState,
}

const NS: f64 = 1e9;
const FAILED_KEYS: usize = 64;

/// The controller (see the module doc).
#[derive(Debug, Clone)]
pub struct Controller {
    p: ControllerParams,
    table: Arc<Table>,
    cache: OnDemand,
    /// Keys whose simulation failed, with why (bounded).
    failed: VecDeque<(OnDemandKey, String)>,
    pending: Option<OnDemandKey>,
    current: Option<Target>,
    proposal: Option<Proposal>,
    last_terrain: Option<TerrainClass>,
    last_terrain_ns: u64,
    last_wheel_ns: u64,
    wheels: Vec<Option<WheelMeasure>>,
    pi: Vec<PiTrim>,
    last_tick_ns: Option<u64>,
    last_command_ns: u64,
    hold: Hold,
    stats: Stats,
    decision: Option<Decision>,
    name_index: HashMap<String, usize>,
    /// The configured wheel of each entry of the last WheelState (reused buffer).
    slots: Vec<usize>,
    /// [`Cell::key`] of every table cell, by index (made once).
    cell_keys: Vec<String>,
    /// Expected (torque, ω) per (soil, cell terrain, radius): one equilibrium solve each.
    loads: HashMap<(String, String, u64), (f64, f64)>,
}

const LOAD_CACHE: usize = 512;

fn secs(a: u64, b: u64) -> f64 {
    a.saturating_sub(b) as f64 / NS
}

impl Controller {
    /// A controller over `table`, started at `start_ns` (inputs count as stale from then on
    /// until they first arrive).
    pub fn new(params: ControllerParams, table: Arc<Table>, start_ns: u64) -> Result<Controller> {
        params.validate()?;
        let n = params.wheel_names.len();
        let name_index = params
            .wheel_names
            .iter()
            .enumerate()
            .map(|(i, s)| (s.clone(), i))
            .collect();
        let cell_keys = table.cells.iter().map(Cell::key).collect();
        Ok(Controller {
            cache: OnDemand::new(params.cache_size),
            p: params,
            table,
            failed: VecDeque::new(),
            pending: None,
            current: None,
            proposal: None,
            last_terrain: None,
            last_terrain_ns: start_ns,
            last_wheel_ns: start_ns,
            wheels: vec![None; n],
            pi: vec![PiTrim::default(); n],
            last_tick_ns: None,
            last_command_ns: start_ns,
            hold: Hold::None,
            stats: Stats::default(),
            decision: None,
            name_index,
            slots: Vec::with_capacity(n),
            cell_keys,
            loads: HashMap::new(),
        })
    }

    pub fn params(&self) -> &ControllerParams {
        &self.p
    }

    /// Replaces the parameters (a live parameter set); they apply from the next step. The
    /// wheel names and the cache size shape the controller's state and cannot change.
    pub fn set_params(&mut self, params: ControllerParams) -> Result<()> {
        params.validate()?;
        if params.wheel_names != self.p.wheel_names || params.cache_size != self.p.cache_size {
            return Err(crate::error::Error::InvalidParameter {
                what: "wheel_names/cache_size".into(),
                value: params.cache_size as f64,
                reason: "cannot change while the controller runs".into(),
            });
        }
        // Expected loads depend on the wheel load, speed and motor: solve them afresh.
        self.loads.clear();
        self.p = params;
        Ok(())
    }
    pub fn table(&self) -> &Arc<Table> {
        &self.table
    }
    pub fn stats(&self) -> &Stats {
        &self.stats
    }
    pub fn current(&self) -> Option<&Target> {
        self.current.as_ref()
    }
    pub fn last_decision(&self) -> Option<&Decision> {
        self.decision.as_ref()
    }
    /// The on-demand simulation being waited for.
    pub fn pending(&self) -> Option<&OnDemandKey> {
        self.pending.as_ref()
    }
    /// Number of cached on-demand results.
    pub fn cached(&self) -> usize {
        self.cache.len()
    }
    /// The PI state of wheel `i`.
    pub fn pi_state(&self, i: usize) -> Option<&PiTrim> {
        self.pi.get(i)
    }

    /// A `terrain_class` message arrived.
    pub fn on_terrain(&mut self, now_ns: u64, msg: &TerrainClass) -> Step {
        let mut step = Step::default();
        if let Err(e) = msg.validate() {
            self.stats.terrain_rejected += 1;
            step.rejected = Some(Rejection {
                topic: "terrain_class",
                reason: e.to_string(),
            });
            return step;
        }
        if f64::from(msg.confidence) < self.p.confidence_threshold {
            self.stats.terrain_low_confidence += 1;
            return step;
        }
        // Resolve the soil before accepting: an unknown label without parameters is refused.
        let soil = match self.resolve_soil(msg) {
            Ok(s) => s,
            Err(reason) => {
                self.stats.terrain_rejected += 1;
                step.rejected = Some(Rejection {
                    topic: "terrain_class",
                    reason,
                });
                return step;
            }
        };
        self.stats.terrain_accepted += 1;
        self.last_terrain_ns = now_ns;
        match self.last_terrain.as_mut() {
            Some(last) => last.assign_from(msg),
            None => self.last_terrain = Some(msg.clone()),
        }
        if self.hold == Hold::StaleTerrain {
            self.hold = Hold::None;
        }
        self.decide(now_ns, msg, soil, &mut step);
        step
    }

    /// A `wheel_state` message arrived.
    pub fn on_wheel_state(&mut self, now_ns: u64, msg: &WheelState) -> Step {
        let mut step = Step::default();
        let reject = |this: &mut Self, step: &mut Step, reason: String| {
            this.stats.wheel_state_rejected += 1;
            step.rejected = Some(Rejection {
                topic: "wheel_state",
                reason,
            });
        };
        if let Err(e) = msg.validate() {
            reject(self, &mut step, e.to_string());
            return step;
        }
        // Each name matched once: its configured wheel, or the message is rejected.
        let mut slots = std::mem::take(&mut self.slots);
        slots.clear();
        for (i, n) in msg.name.iter().enumerate() {
            match self.wheel_index(i, n) {
                Some(k) => slots.push(k),
                None => {
                    self.slots = slots;
                    let reason = format!(
                        "WheelState.name[{i}] = '{n}' is not a configured wheel ({})",
                        self.p.wheel_names.join(", ")
                    );
                    reject(self, &mut step, reason);
                    return step;
                }
            }
        }
        self.stats.wheel_state_accepted += 1;
        self.last_wheel_ns = now_ns;
        for (i, &k) in slots.iter().enumerate() {
            let m = WheelMeasure {
                radius_m: msg.radius_m.get(i).copied().unwrap_or(0.0),
                width_m: msg.width_m.get(i).copied().unwrap_or(0.0),
                omega_rad_s: msg.angular_velocity_rad_s.get(i).copied().unwrap_or(0.0),
                status: msg
                    .actuator_status
                    .get(i)
                    .copied()
                    .unwrap_or(WheelState::IDLE),
            };
            if let Some(w) = self.wheels.get_mut(k) {
                *w = Some(m);
            }
        }
        self.slots = slots;
        if self.hold == Hold::StaleWheelState {
            self.hold = Hold::None;
        }
        let fault = self.faulted_wheels();
        if !fault.is_empty() && self.hold != Hold::Fault {
            self.hold = Hold::Fault;
            let reason = format!(
                "actuator FAULT on {}: holding the current configuration",
                fault.join(", ")
            );
            step.reconfig = self.hold_message(now_ns, reason);
        } else if fault.is_empty() && self.hold == Hold::Fault {
            self.hold = Hold::None;
            self.try_commit(now_ns, &mut step);
        } else if self.hold == Hold::None {
            self.maybe_retry(now_ns, &mut step);
        }
        step
    }

    /// The result of a [`Request::Simulate`].
    pub fn on_simulated(&mut self, now_ns: u64, key: &OnDemandKey, outcome: SimOutcome) -> Step {
        let mut step = Step::default();
        if self.pending.as_ref() == Some(key) {
            self.pending = None;
        }
        match outcome {
            SimOutcome::Done(cell) => {
                self.stats.simulations_done += 1;
                self.cache.insert(key.clone(), cell);
            }
            SimOutcome::Failed(why) => {
                self.stats.simulations_failed += 1;
                self.remember_failure(key.clone(), why);
            }
            SimOutcome::TimedOut => {
                self.stats.simulations_failed += 1;
                self.remember_failure(key.clone(), "time budget exceeded".into());
            }
        }
        if let Some(msg) = self.last_terrain.clone() {
            if let Ok(soil) = self.resolve_soil(&msg) {
                self.decide(now_ns, &msg, soil, &mut step);
            }
        }
        step
    }

    /// Periodic step: stale-input checks and the PWM setpoint.
    pub fn tick(&mut self, now_ns: u64) -> Step {
        let mut step = Step::default();
        let terrain_stale = secs(now_ns, self.last_terrain_ns) >= self.p.terrain_timeout_s;
        let wheel_stale = secs(now_ns, self.last_wheel_ns) >= self.p.wheel_state_timeout_s;
        if self.hold != Hold::Fault {
            let stale = if terrain_stale {
                Some((
                    Hold::StaleTerrain,
                    "terrain_class",
                    self.p.terrain_timeout_s,
                ))
            } else if wheel_stale {
                Some((
                    Hold::StaleWheelState,
                    "wheel_state",
                    self.p.wheel_state_timeout_s,
                ))
            } else {
                None
            };
            match stale {
                Some((h, topic, t)) if self.hold != h => {
                    self.hold = h;
                    let action = match self.p.stale_action {
                        StaleAction::Stop => "stop (zero PWM)",
                        StaleAction::Hold => "hold",
                    };
                    let reason = format!("{topic} stale (no valid message for {t} s): {action}");
                    step.reconfig = self.hold_message(now_ns, reason);
                }
                None if matches!(self.hold, Hold::StaleTerrain | Hold::StaleWheelState) => {
                    self.hold = Hold::None;
                }
                _ => {}
            }
        }
        if step.reconfig.is_none() && self.hold == Hold::None {
            self.try_commit(now_ns, &mut step);
        }
        let dt = self
            .last_tick_ns
            .map(|t| secs(now_ns, t).min(1.0))
            .unwrap_or(0.0);
        self.last_tick_ns = Some(now_ns);
        step.pwm = Some(self.pwm(now_ns, dt, terrain_stale, wheel_stale));
        step
    }

    /// Zero duty on every wheel (shutdown); clears the PI state.
    pub fn stop(&mut self, now_ns: u64) -> PwmSetpoint {
        for pi in &mut self.pi {
            pi.reset();
        }
        PwmSetpoint {
            header: Header::at(now_ns, self.p.frame_id.clone()),
            name: self.p.wheel_names.clone(),
            duty_cycle: vec![0.0; self.p.wheel_names.len()],
        }
    }

    fn pwm(&mut self, now_ns: u64, dt: f64, terrain_stale: bool, wheel_stale: bool) -> PwmSetpoint {
        let stop = (terrain_stale || wheel_stale) && self.p.stale_action == StaleAction::Stop;
        let Some(target) = self.current.as_ref().filter(|_| !stop) else {
            return self.stop(now_ns);
        };
        let ff = if self.p.target_speed_m_s > 0.0 {
            self.p.motor.duty_for(target.torque_nm, target.omega_rad_s)
        } else {
            0.0
        };
        let omega_target = target.omega_rad_s;
        let use_pi = self.p.pi.enabled && !wheel_stale && self.p.target_speed_m_s > 0.0;
        let mut duty = Vec::with_capacity(self.wheels.len());
        for (w, pi) in self.wheels.iter().zip(self.pi.iter_mut()) {
            let d = match w {
                Some(m) if use_pi => pi.step(&self.p.pi, ff, omega_target - m.omega_rad_s, dt),
                _ => {
                    pi.reset();
                    ff
                }
            };
            duty.push(d);
        }
        PwmSetpoint {
            header: Header::at(now_ns, self.p.frame_id.clone()),
            name: self.p.wheel_names.clone(),
            duty_cycle: duty,
        }
    }

    /// The configured index of wheel `name`, looked up first at `i` (names are unique).
    fn wheel_index(&self, i: usize, name: &str) -> Option<usize> {
        if self.p.wheel_names.get(i).is_some_and(|n| n == name) {
            return Some(i);
        }
        self.name_index.get(name).copied()
    }

    fn faulted_wheels(&self) -> Vec<String> {
        self.wheels
            .iter()
            .zip(&self.p.wheel_names)
            .filter(|(w, _)| matches!(w, Some(m) if m.status == WheelState::FAULT))
            .map(|(_, n)| n.clone())
            .collect()
    }

    fn any_moving(&self) -> bool {
        self.wheels
            .iter()
            .any(|w| matches!(w, Some(m) if m.status == WheelState::MOVING))
    }

    /// The soil to decide with: a table soil by label, the nearest table soil to estimated
    /// parameters (within the table's threshold), or the estimate itself.
    fn resolve_soil(&self, msg: &TerrainClass) -> std::result::Result<Soil, String> {
        let estimate = msg
            .has_soil_parameters
            .then(|| msg.soil_parameters.estimate());
        self.table
            .resolve_soil(&msg.soil, estimate.as_ref())
            .map_err(|e| format!("TerrainClass.soil: {e}"))
    }

    /// Works out the proposal for this terrain and commits it when the dwell allows.
    fn decide(&mut self, now_ns: u64, msg: &TerrainClass, soil: Soil, step: &mut Step) {
        let Some(target) = self.propose(now_ns, msg, &soil, step) else {
            return;
        };
        let same = self
            .proposal
            .as_ref()
            .map(|p| same_target(&p.target, &target))
            .unwrap_or(false);
        if !same {
            self.proposal = Some(Proposal {
                target,
                since_ns: now_ns,
            });
        } else if let Some(p) = self.proposal.as_mut() {
            // Same wheel size and cell: keep the original start time, refresh the details.
            p.target = target;
        }
        if self.hold == Hold::None {
            self.try_commit(now_ns, step);
        }
    }

    /// A target for this terrain, or `None` while holding for a simulation.
    fn propose(
        &mut self,
        now_ns: u64,
        msg: &TerrainClass,
        soil: &Soil,
        step: &mut Step,
    ) -> Option<Target> {
        let previous = self.current.as_ref().and_then(|c| c.table_cell);
        let table = Arc::clone(&self.table);
        let keys = &self.cell_keys;
        let decision = super::decide::from_table_with(
            &table,
            &soil.name,
            msg.slope_deg,
            msg.obstacle_height_m,
            previous,
            self.p.hysteresis,
            |i, cell| {
                let key = match keys.get(i) {
                    Some(k) => std::borrow::Cow::Borrowed(k.as_str()),
                    None => std::borrow::Cow::Owned(cell.key()),
                };
                format!("table: {key} (confidence {:.2})", msg.confidence)
            },
        );
        let miss = match decision {
            TableDecision::Choose {
                cell,
                candidate,
                reason,
            } => {
                let c = table.cells.get(cell)?;
                return self.target_from(
                    c,
                    candidate,
                    Some(cell),
                    WheelReconfig::TABLE,
                    soil,
                    reason,
                );
            }
            TableDecision::Hold { reason, .. } => {
                self.note_hold(now_ns, reason, step);
                return None;
            }
            TableDecision::Miss(m) => m,
        };
        let terrain = self
            .table
            .on_demand_terrain(msg.slope_deg, msg.obstacle_height_m);
        let key = OnDemandKey::new(soil, terrain);
        if let Some(cell) = self.cache.get(&key) {
            // Simulated already and every candidate got stuck: hold, do not ask again.
            let w = match super::decide::from_simulated(cell, &table) {
                Ok(w) => w,
                Err(reason) => {
                    self.note_hold(now_ns, reason, step);
                    return None;
                }
            };
            let reason = format!("simulated on demand ({miss}): {}", cell.key());
            let cell = cell.clone();
            return self.target_from(&cell, w, None, WheelReconfig::SIMULATED, soil, reason);
        }
        let failed = self
            .failed
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, why)| why.clone());
        if self.p.on_demand && failed.is_none() {
            if self.pending.is_none() {
                self.pending = Some(key.clone());
                self.stats.simulations_requested += 1;
                step.requests.push(Request::Simulate {
                    key: key.clone(),
                    soil: soil.clone(),
                    terrain: key.terrain(),
                });
            }
            let reason = format!("{miss}: simulating on demand, holding until then");
            self.note_hold(now_ns, reason, step);
            return None;
        }
        let why = match failed {
            Some(w) => format!("on-demand simulation: {w}"),
            None => "on-demand simulation disabled".to_string(),
        };
        self.fallback(msg, soil, &format!("{miss}; {why}"))
    }

    /// The nearest table entry: nearest table soil, terrain clamped into the grid.
    fn fallback(&mut self, msg: &TerrainClass, soil: &Soil, why: &str) -> Option<Target> {
        let table = Arc::clone(&self.table);
        let near = table.soil(&soil.name).or_else(|| {
            table.soils.iter().min_by(|a, b| {
                crate::table::soil_distance(a, soil)
                    .total_cmp(&crate::table::soil_distance(b, soil))
            })
        })?;
        let g = &table.grid;
        let slope_lo = g.slopes_deg.iter().copied().fold(0.0_f64, f64::min);
        let slope_hi = g.slopes_deg.iter().copied().fold(0.0_f64, f64::max);
        let obs_hi = g.obstacles_m.iter().copied().fold(0.0_f64, f64::max);
        let q = Query {
            soil: &near.name,
            slope_deg: msg.slope_deg.clamp(slope_lo, slope_hi),
            obstacle_m: msg.obstacle_height_m.clamp(0.0, obs_hi),
        };
        let hit = table.lookup(&q, None, 0.0).ok()?;
        let cell = table.cells.get(hit.cell)?;
        self.stats.fallbacks += 1;
        let reason = format!("fallback to nearest table entry {} ({why})", cell.key());
        self.target_from(
            cell,
            hit.candidate,
            Some(hit.cell),
            WheelReconfig::FALLBACK,
            near,
            reason,
        )
    }

    /// A target for candidate `candidate` of `cell`; the expected load uses the cell's own
    /// terrain (the conditions its metrics were simulated for).
    fn target_from(
        &mut self,
        cell: &Cell,
        candidate: usize,
        table_cell: Option<usize>,
        source: u8,
        soil: &Soil,
        reason: String,
    ) -> Option<Target> {
        let c = *self.table.candidates.get(candidate)?;
        let metrics = *cell.metrics.get(candidate)?;
        let slope_deg = match cell.terrain {
            TerrainKind::Slope { slope_deg } => slope_deg,
            _ => 0.0,
        };
        // A table cell's key is kept; an on-demand cell's is made.
        let terrain_key = match table_cell.and_then(|i| self.cell_keys.get(i)) {
            Some(k) => k.clone(),
            None => cell.key(),
        };
        let key = (soil.name.clone(), terrain_key.clone(), c.radius_m.to_bits());
        let (torque_nm, omega_rad_s) = match self.loads.get(&key) {
            Some(v) => *v,
            None => {
                let v = self.expected_load(soil, c, metrics.slip, slope_deg);
                if self.loads.len() >= LOAD_CACHE {
                    self.loads.clear();
                }
                self.loads.insert(key, v);
                v
            }
        };
        Some(Target {
            candidate: c,
            terrain_key,
            table_cell,
            source,
            metrics,
            torque_nm,
            omega_rad_s,
            reason,
        })
    }

    /// Expected wheel torque and speed: the rigid-wheel equilibrium (4.12–4.14) at the
    /// normal load W·cos(slope) and the expected slip, and ω = v / (r (1 − s)) from (4.1).
    fn expected_load(&self, soil: &Soil, c: Candidate, slip: f64, slope_deg: f64) -> (f64, f64) {
        let s = slip.clamp(0.0, 0.95);
        let omega = self.p.target_speed_m_s / (c.radius_m * (1.0 - s));
        let load = self.p.wheel_load_n * slope_deg.to_radians().cos().max(0.05);
        let torque = Wheel::new(c.radius_m, c.width_m)
            .and_then(|w| rigid_equilibrium(soil, &w, load, s))
            .map(|e| e.forces.torque_nm)
            .ok()
            .filter(|t| t.is_finite())
            .unwrap_or(0.0);
        (torque, if omega.is_finite() { omega } else { 0.0 })
    }

    /// Commits the proposal when its dwell is over (immediately when nothing is commanded
    /// yet) and it changes the wheel size; same size: refresh the expectations silently.
    fn try_commit(&mut self, now_ns: u64, step: &mut Step) {
        if self.hold != Hold::None {
            return;
        }
        let Some(p) = self.proposal.as_ref() else {
            return;
        };
        let due = self.current.is_none() || secs(now_ns, p.since_ns) >= self.p.dwell_time_s;
        if !due {
            return;
        }
        let changed = self
            .current
            .as_ref()
            .map(|c| !same_size(&c.candidate, &p.target.candidate, 1e-9))
            .unwrap_or(true);
        if changed {
            let target = p.target.clone();
            self.command(now_ns, target, step);
        } else if let Some(cur) = self.current.as_ref() {
            // Same wheel size: no new command, but the decision (and its reason) is recorded
            // for /diagnostics and the expectations follow the new cell.
            if cur.terrain_key != p.target.terrain_key || cur.source != p.target.source {
                let target = p.target.clone();
                let reason = format!("{} (same wheel size, not re-sent)", target.reason);
                self.record(
                    now_ns,
                    &target.terrain_key,
                    target.source,
                    target.candidate.radius_m,
                    &reason,
                );
                self.current = Some(target);
            }
        }
    }

    fn command(&mut self, now_ns: u64, target: Target, step: &mut Step) {
        self.stats.reconfigurations += 1;
        self.last_command_ns = now_ns;
        for pi in &mut self.pi {
            pi.reset();
        }
        step.reconfig = Some(self.reconfig_message(now_ns, &target, &target.reason));
        self.record(
            now_ns,
            &target.terrain_key,
            target.source,
            target.candidate.radius_m,
            &target.reason,
        );
        self.current = Some(target);
    }

    /// Re-sends the current command when every actuator is idle but a wheel is not at the
    /// target after `retry_s`; never while an actuator moves.
    fn maybe_retry(&mut self, now_ns: u64, step: &mut Step) {
        let Some(cur) = self.current.as_ref() else {
            return;
        };
        if cur.source == WheelReconfig::HOLD || self.any_moving() {
            return;
        }
        if secs(now_ns, self.last_command_ns) < self.p.retry_s {
            return;
        }
        let off = self
            .wheels
            .iter()
            .zip(&self.p.wheel_names)
            .find(|(w, _)| {
                matches!(w, Some(m) if (m.radius_m - cur.candidate.radius_m).abs() > self.p.radius_tolerance_m)
            })
            .map(|(w, n)| (n.clone(), w.map(|m| m.radius_m).unwrap_or(0.0)));
        if let Some((name, r)) = off {
            let reason = format!(
                "re-sent: {name} idle at r = {r:.4} m, target {:.4} m; {}",
                cur.candidate.radius_m, cur.reason
            );
            self.last_command_ns = now_ns;
            step.reconfig = Some(self.reconfig_message(now_ns, cur, &reason));
        }
    }

    /// Records a hold decision and publishes it once per distinct reason.
    fn note_hold(&mut self, now_ns: u64, reason: String, step: &mut Step) {
        let repeated = self
            .decision
            .as_ref()
            .map(|d| d.source == WheelReconfig::HOLD && d.reason == reason)
            .unwrap_or(false);
        if !repeated && self.hold == Hold::None {
            step.reconfig = self.hold_message(now_ns, reason);
        }
    }

    /// A HOLD message: the wheels stay where they are (measured geometry, else the target);
    /// `None` (decision recorded only) while neither is known.
    fn hold_message(&mut self, now_ns: u64, reason: String) -> Option<WheelReconfig> {
        let fallback = self.current.as_ref().map(|c| c.candidate);
        let n = self.p.wheel_names.len();
        let mut radius = Vec::with_capacity(n);
        let mut width = Vec::with_capacity(n);
        for w in &self.wheels {
            let r = w
                .map(|m| m.radius_m)
                .or(fallback.map(|c| c.radius_m))
                .unwrap_or(0.0);
            let b = w
                .map(|m| m.width_m)
                .or(fallback.map(|c| c.width_m))
                .unwrap_or(0.0);
            radius.push(r);
            width.push(b);
        }
        let (key, metrics) = self
            .current
            .as_ref()
            .map(|c| (c.terrain_key.clone(), c.metrics))
            .unwrap_or_else(|| {
                (
                    String::new(),
                    Metrics {
                        slip: 0.0,
                        egp_pa: 0.0,
                        power_w: 0.0,
                        stuck: false,
                    },
                )
            });
        let r0 = radius.first().copied().unwrap_or(0.0);
        self.record(now_ns, &key, WheelReconfig::HOLD, r0, &reason);
        if radius.iter().chain(&width).any(|v| v.is_nan() || *v <= 0.0) {
            return None;
        }
        Some(WheelReconfig {
            header: Header::at(now_ns, self.p.frame_id.clone()),
            name: self.p.wheel_names.clone(),
            radius_m: radius,
            width_m: width,
            source: WheelReconfig::HOLD,
            terrain_key: key,
            expected_slip: metrics.slip.clamp(-1.0, 1.0),
            expected_power_w: metrics.power_w,
            expected_egp_pa: metrics.egp_pa,
            reason,
        })
    }

    fn reconfig_message(&self, now_ns: u64, t: &Target, reason: &str) -> WheelReconfig {
        let n = self.p.wheel_names.len();
        WheelReconfig {
            header: Header::at(now_ns, self.p.frame_id.clone()),
            name: self.p.wheel_names.clone(),
            radius_m: vec![t.candidate.radius_m; n],
            width_m: vec![t.candidate.width_m; n],
            source: t.source,
            terrain_key: t.terrain_key.clone(),
            expected_slip: t.metrics.slip.clamp(-1.0, 1.0),
            expected_power_w: t.metrics.power_w,
            expected_egp_pa: t.metrics.egp_pa,
            reason: reason.to_string(),
        }
    }

    fn record(&mut self, now_ns: u64, key: &str, source: u8, radius_m: f64, reason: &str) {
        self.decision = Some(Decision {
            at_ns: now_ns,
            terrain_key: key.to_string(),
            source,
            radius_m,
            reason: reason.to_string(),
        });
    }

    fn remember_failure(&mut self, key: OnDemandKey, why: String) {
        if !self.failed.iter().any(|(k, _)| *k == key) {
            self.failed.push_back((key, why));
        }
        while self.failed.len() > FAILED_KEYS {
            self.failed.pop_front();
        }
    }
}

fn same_size(a: &Candidate, b: &Candidate, tol: f64) -> bool {
    (a.radius_m - b.radius_m).abs() <= tol && (a.width_m - b.width_m).abs() <= tol
}

fn same_target(a: &Target, b: &Target) -> bool {
    same_size(&a.candidate, &b.candidate, 1e-9) && a.terrain_key == b.terrain_key
}
