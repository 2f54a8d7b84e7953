//! The rover adapter: one rule between the rover's ROS messages and the planar plant, used by
//! the HIL plant node (`crate::ros::plant_node`) and the bag replay (`crate::replay`).
//!
//! - **Wheel names** ([`WheelMap`]): the plant is the thesis's one-side model (Fig. 4.8: rear,
//!   middle, front); both sides see the same wheel. A wheel name says its position: it
//!   contains exactly one of `front`, `middle`, `rear` (any case), e.g. `front_left`,
//!   `RearRight`, `wheel_middle_l`. Every one of the three positions needs at least one name.
//!   A name with no position word, or two, is an error naming the field and index (no
//!   fallback by list position: reordering the list must not move a wheel).
//! - **Duties** ([`WheelMap::duties`]): a `pwm_setpoint` is applied whole or not at all. It is
//!   refused when its arrays differ in length, a name is not one of the rover's wheels, or a
//!   duty is not finite or outside ±100 % ([`Motor::check_duty`]); nothing out of range
//!   reaches the motors. The duties of the names on one plant wheel (left and right) are
//!   averaged; a plant wheel the message does not name keeps its duty.
//! - **Messages**: [`WheelMap::wheel_state`] (every configured name, from its plant wheel)
//!   and [`plant_state`] (the plant's ground truth), each built here only.
//! - **Actuator status**: [`status_code`], the one mapping onto the messages' IDLE / MOVING /
//!   FAULT codes.

use super::{ActuatorStatus, Plant, PlantState};
use crate::error::{Error, Result};
use crate::msgs::{
    check_lengths, Header, PlantState as PlantStateMsg, PwmSetpoint, Time,
    WheelState as WheelStateMsg,
};
use crate::physics::Motor;

/// The plant's wheels in index order (0 rear, 1 middle, 2 front: thesis Fig. 4.8).
pub const PLANT_WHEELS: [&str; 3] = ["rear", "middle", "front"];

/// The message code of an actuator status (`WheelState` and `PlantState`).
pub fn status_code(status: ActuatorStatus) -> u8 {
    match status {
        ActuatorStatus::Idle => WheelStateMsg::IDLE,
        ActuatorStatus::Moving => WheelStateMsg::MOVING,
        ActuatorStatus::Fault => WheelStateMsg::FAULT,
    }
}

/// The plant wheel (index into [`PLANT_WHEELS`]) a wheel name says it is, or why it says none.
pub fn plant_wheel(name: &str) -> std::result::Result<usize, String> {
    let lower = name.to_lowercase();
    let found: Vec<usize> = (0..PLANT_WHEELS.len())
        .filter(|&k| PLANT_WHEELS.get(k).is_some_and(|w| lower.contains(w)))
        .collect();
    match found.as_slice() {
        [k] => Ok(*k),
        [] => Err(format!(
            "'{name}' does not say its position: a wheel name contains one of front, middle, rear"
        )),
        _ => Err(format!(
            "'{name}' names more than one position (front, middle, rear)"
        )),
    }
}

/// The rover's wheel names and the plant wheel each stands for (see the module rule).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct WheelMap {
    names: Vec<String>,
    wheel: Vec<usize>,
}

impl WheelMap {
    /// Maps `names`, given by the setting `field` (named in errors with the index).
    pub fn new(field: &str, names: &[String]) -> Result<WheelMap> {
        let err = |msg: String| Error::Config {
            file: field.into(),
            line: None,
            msg,
        };
        let mut wheel = Vec::with_capacity(names.len());
        for (i, n) in names.iter().enumerate() {
            if names[..i].contains(n) {
                return Err(err(format!("{field}[{i}] = '{n}' is given twice")));
            }
            wheel.push(plant_wheel(n).map_err(|e| err(format!("{field}[{i}] = {e}")))?);
        }
        for (k, w) in PLANT_WHEELS.iter().enumerate() {
            if !wheel.contains(&k) {
                return Err(err(format!(
                    "{field} ({}) has no {w} wheel: each of front, middle and rear needs a name",
                    names.join(", ")
                )));
            }
        }
        Ok(WheelMap {
            names: names.to_vec(),
            wheel,
        })
    }

    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The plant wheel of a configured name.
    pub fn wheel_of(&self, name: &str) -> Option<usize> {
        let i = self.names.iter().position(|n| n == name)?;
        self.wheel.get(i).copied()
    }

    /// The plant's duties after `msg` (the module's duty rule) given the duties `current`, or
    /// why the setpoint is refused (naming the field).
    pub fn duties(
        &self,
        msg: &PwmSetpoint,
        current: [f64; 3],
    ) -> std::result::Result<[f64; 3], String> {
        check_lengths(
            "PwmSetpoint",
            msg.name.len(),
            &[("duty_cycle", msg.duty_cycle.len())],
        )
        .map_err(|e| e.to_string())?;
        let mut sum = [0.0; 3];
        let mut n = [0u32; 3];
        for (i, (name, d)) in msg.name.iter().zip(&msg.duty_cycle).enumerate() {
            let d = Motor::check_duty(*d).map_err(|e| format!("duty_cycle[{i}]: {e}"))?;
            let k = self.wheel_of(name).ok_or_else(|| {
                format!(
                    "name[{i}] = '{name}' is not a wheel of this rover ({})",
                    self.names.join(", ")
                )
            })?;
            if let (Some(s), Some(c)) = (sum.get_mut(k), n.get_mut(k)) {
                *s += d;
                *c += 1;
            }
        }
        let mut out = current;
        for ((o, s), c) in out.iter_mut().zip(sum).zip(n) {
            if c > 0 {
                *o = s / f64::from(c);
            }
        }
        Ok(out)
    }

    /// The plant wheel of the configured name `name`, looked up first at index `i` (where a
    /// message listing the wheels in the configured order has it).
    pub fn wheel_at(&self, i: usize, name: &str) -> Option<usize> {
        match (self.names.get(i), self.wheel.get(i)) {
            (Some(n), Some(&k)) if n == name => Some(k),
            _ => self.wheel_of(name),
        }
    }

    /// A `wheel_state` of every configured wheel from the plant's state, stamped `stamp_ns`.
    pub fn wheel_state(&self, st: &PlantState, stamp_ns: u64, frame_id: &str) -> WheelStateMsg {
        let mut msg = WheelStateMsg::default();
        self.fill_wheel_state(st, stamp_ns, frame_id, &mut msg);
        msg
    }

    /// [`WheelMap::wheel_state`] written into `msg`, reusing its buffers (a caller that keeps
    /// `msg` builds each message without allocating).
    pub fn fill_wheel_state(
        &self,
        st: &PlantState,
        stamp_ns: u64,
        frame_id: &str,
        msg: &mut WheelStateMsg,
    ) {
        let status = status_code(st.actuator);
        let wheel = |k: usize| st.wheels.get(k);
        let per = |v: &mut Vec<f64>, f: &dyn Fn(usize) -> f64| {
            v.clear();
            v.extend(self.wheel.iter().map(|&k| f(k)));
        };
        msg.header.stamp = Time::from_nanos(stamp_ns);
        if msg.header.frame_id != frame_id {
            msg.header.frame_id.clear();
            msg.header.frame_id.push_str(frame_id);
        }
        if msg.name != self.names {
            msg.name.clone_from(&self.names);
        }
        per(&mut msg.radius_m, &|_| st.radius_m);
        per(&mut msg.width_m, &|_| st.width_m);
        per(&mut msg.angular_velocity_rad_s, &|k| {
            wheel(k).map_or(0.0, |w| w.omega_rad_s)
        });
        per(&mut msg.motor_current_a, &|k| {
            wheel(k).map_or(0.0, |w| w.motor.current_a)
        });
        per(&mut msg.duty_cycle, &|k| {
            wheel(k).map_or(0.0, |w| w.duty_pct)
        });
        msg.actuator_status.clear();
        msg.actuator_status.resize(self.names.len(), status);
    }

    /// The simulated angular velocity (rad/s) and radius (m) of the configured wheel `name`
    /// (looked up first at index `i`), as [`WheelMap::wheel_state`] gives them.
    pub fn simulated(&self, st: &PlantState, i: usize, name: &str) -> Option<(f64, f64)> {
        let k = self.wheel_at(i, name)?;
        Some((st.wheels.get(k).map_or(0.0, |w| w.omega_rad_s), st.radius_m))
    }
}

/// The plant's ground truth as a `PlantState` message, stamped `stamp_ns`; `ground_y` gives
/// the ground height under a wheel centre's x.
pub fn plant_state(
    plant: &Plant,
    ground_y: &dyn Fn(f64) -> f64,
    stamp_ns: u64,
    frame_id: &str,
) -> PlantStateMsg {
    let st = plant.state();
    let m = plant.metrics();
    let w = &st.wheels;
    PlantStateMsg {
        header: Header::at(stamp_ns, frame_id.to_string()),
        time_s: plant.time_s(),
        pivot_b_x_m: st.pivot_b_m[0],
        pivot_b_y_m: st.pivot_b_m[1],
        cg_x_m: st.cg_m[0],
        cg_y_m: st.cg_m[1],
        pitch_deg: st.pitch_deg,
        bogie_deg: st.bogie_deg,
        radius_m: st.radius_m,
        width_m: st.width_m,
        actuator_status: status_code(st.actuator),
        power_w: st.power_w,
        energy_j: m.energy_j,
        distance_m: m.distance_m,
        wheel_name: PLANT_WHEELS.iter().map(|s| s.to_string()).collect(),
        wheel_x_m: w.iter().map(|w| w.centre_m[0]).collect(),
        wheel_y_m: w.iter().map(|w| w.centre_m[1]).collect(),
        ground_y_m: w.iter().map(|w| ground_y(w.centre_m[0])).collect(),
        sinkage_m: w.iter().map(|w| w.sinkage_m).collect(),
        slip: w.iter().map(|w| w.slip).collect(),
        drawbar_pull_n: w.iter().map(|w| w.drawbar_pull_n).collect(),
        normal_force_n: w.iter().map(|w| w.normal_force_n).collect(),
        motor_torque_nm: w.iter().map(|w| w.motor.torque_nm).collect(),
        motor_power_w: w.iter().map(|w| w.motor.power_w).collect(),
        egp_pa: w.iter().map(|w| w.egp_pa).collect(),
        duty_cycle: w.iter().map(|w| w.duty_pct).collect(),
    }
}
