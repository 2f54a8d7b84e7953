//! DC drive motor with PWM (thesis 4.3, eqs 4.24–4.30). All quantities are at the
//! wheel shaft (the thesis's 30 N·m / 50 rpm figures are a gear-motor's output).

use serde::{Deserialize, Serialize};

use crate::error::{in_range, non_negative, positive, Result};

/// How duty cycle shapes the torque–speed line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MotorLaw {
    /// Thesis (4.25–4.27): stall torque fixed, no-load speed ωn' = ωn·δ/100.
    Thesis,
    /// Armature law: τ = τs·δ/100 − (τs/ωn)·ω; stall torque and no-load speed both scale with δ.
    Armature,
}

/// Motor parameters (thesis Table 4.1 defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Motor {
    /// Supply voltage V_operating (4.29), V.
    pub voltage_v: f64,
    /// Stall torque τs at 100 % duty, N·m.
    pub stall_torque_nm: f64,
    /// No-load speed ωn at 100 % duty, rpm.
    pub no_load_speed_rpm: f64,
    /// Stall current Is (4.30), A.
    pub stall_current_a: f64,
    /// No-load current I0, A (added to 4.30's current while the motor is energised).
    #[serde(default)]
    pub no_load_current_a: f64,
    pub law: MotorLaw,
}

impl Default for Motor {
    /// Table 4.1: 24 V, 30 N·m, 50 rpm; stall current 10 A from the thesis code.
    fn default() -> Self {
        Motor {
            voltage_v: 24.0,
            stall_torque_nm: 30.0,
            no_load_speed_rpm: 50.0,
            stall_current_a: 10.0,
            no_load_current_a: 0.0,
            law: MotorLaw::Thesis,
        }
    }
}

/// One operating point of the motor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MotorOutput {
    pub torque_nm: f64,
    pub current_a: f64,
    /// Electrical input power V·I (4.28), W; negative when the motor regenerates.
    pub power_w: f64,
}

impl Motor {
    /// Checks parameters for NaN and sign.
    pub fn validate(&self) -> Result<()> {
        positive("motor voltage_v", self.voltage_v)?;
        positive("motor stall_torque_nm", self.stall_torque_nm)?;
        positive("motor no_load_speed_rpm", self.no_load_speed_rpm)?;
        positive("motor stall_current_a", self.stall_current_a)?;
        non_negative("motor no_load_current_a", self.no_load_current_a)?;
        Ok(())
    }

    /// ωn at 100 % duty, rad/s.
    pub fn no_load_speed_rad_s(&self) -> f64 {
        self.no_load_speed_rpm * std::f64::consts::PI / 30.0
    }

    /// Shaft torque at duty `duty_pct` (−100..100 %) and speed `omega` (rad/s), limited to
    /// ±τs. Thesis law (4.27): τ = τs·sgn δ − τs·ω/(ωn·|δ|/100); armature law:
    /// τ = τs·δ/100 − τs·ω/ωn.
    pub fn torque(&self, duty_pct: f64, omega_rad_s: f64) -> f64 {
        let ts = self.stall_torque_nm;
        let wn = self.no_load_speed_rad_s();
        let d = duty_pct.clamp(-100.0, 100.0);
        let tau = match self.law {
            MotorLaw::Thesis => {
                let wn_d = wn * d.abs().max(1e-6) / 100.0;
                ts * sign(d) - ts * omega_rad_s / wn_d
            }
            MotorLaw::Armature => ts * d / 100.0 - ts * omega_rad_s / wn,
        };
        tau.clamp(-ts, ts)
    }

    /// Current for a shaft torque (4.30), plus the no-load current while energised.
    pub fn current(&self, duty_pct: f64, torque_nm: f64) -> f64 {
        let i = torque_nm * self.stall_current_a / self.stall_torque_nm;
        if duty_pct.abs() > 0.0 {
            i + self.no_load_current_a * sign(i)
        } else {
            i
        }
    }

    /// Torque, current and input power (4.27–4.30) at one operating point.
    pub fn output(&self, duty_pct: f64, omega_rad_s: f64) -> MotorOutput {
        let torque_nm = self.torque(duty_pct, omega_rad_s);
        let current_a = self.current(duty_pct, torque_nm);
        let v = duty_pct.clamp(-100.0, 100.0) / 100.0 * self.voltage_v;
        MotorOutput {
            torque_nm,
            current_a,
            power_w: v * current_a,
        }
    }

    /// Duty (percent) at which the motor delivers `torque_nm` at `omega_rad_s` — the inverse
    /// of [`Motor::torque`], for feed-forward. Clamped to ±100 %.
    pub fn duty_for(&self, torque_nm: f64, omega_rad_s: f64) -> f64 {
        let ts = self.stall_torque_nm;
        let wn = self.no_load_speed_rad_s();
        let d = match self.law {
            MotorLaw::Armature => 100.0 * (torque_nm / ts + omega_rad_s / wn),
            MotorLaw::Thesis => {
                // For δ > 0: τ = τs − τs·ω·100/(ωn·δ)  ⇒  δ = 100·τs·ω / (ωn·(τs − τ));
                // reverse drive is the mirror image.
                let dir = if torque_nm != 0.0 {
                    sign(torque_nm)
                } else {
                    sign(omega_rad_s)
                };
                let (t, w) = (dir * torque_nm, (dir * omega_rad_s).max(0.0));
                if t >= ts {
                    100.0 * dir
                } else {
                    dir * 100.0 * ts * w / (wn * (ts - t))
                }
            }
        };
        if d.is_finite() {
            d.clamp(-100.0, 100.0)
        } else {
            0.0
        }
    }

    /// Validated duty: finite and within ±100 %.
    pub fn check_duty(duty_pct: f64) -> Result<f64> {
        in_range("duty_cycle (percent)", duty_pct, -100.0, 100.0)
    }
}

fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}
