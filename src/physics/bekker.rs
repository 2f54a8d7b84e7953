//! Closed-form Bekker mobility metrics of a rigid wheel on soft soil (thesis §3.2.2–3.2.3):
//! static sinkage (3.12, corrected), compaction (3.10), bulldozing (3.11) and gravitational
//! (3.13) resistance, driving power (3.5–3.9) and effective ground pressure (3.18).

use crate::error::{in_range, positive, Error, Result};
use crate::physics::soil::Soil;

/// Motion resistances of one wheel, N, and the static sinkage they come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resistances {
    /// Static sinkage z (3.12), m.
    pub sinkage_m: f64,
    /// Compaction resistance Rc (3.10), N.
    pub compaction_n: f64,
    /// Bulldozing resistance Rb (3.11), N.
    pub bulldozing_n: f64,
    /// Gravitational resistance Rg (3.13), N.
    pub gravitational_n: f64,
}

impl Resistances {
    /// R_total = Rc + Rb + Rg, the resistance in (3.8).
    pub fn total_n(&self) -> f64 {
        self.compaction_n + self.bulldozing_n + self.gravitational_n
    }
}

fn check_wheel(load_n: f64, radius_m: f64, width_m: f64) -> Result<()> {
    positive("wheel load (N)", load_n)?;
    positive("wheel radius (m)", radius_m)?;
    positive("wheel width (m)", width_m)?;
    Ok(())
}

fn check_soil_n(soil: &Soil) -> Result<f64> {
    let n = soil.n;
    if !(n.is_finite() && n > 0.0 && n < 3.0) {
        return Err(Error::InvalidParameter {
            what: format!("soil '{}': n", soil.name),
            value: n,
            reason: "Bekker's closed forms (3.10)/(3.12) need 0 < n < 3".into(),
        });
    }
    Ok(n)
}

/// Static sinkage (3.12) with the erratum in docs/thesis_errata.md:
/// z = [3W / ((3 − n)(kc + b·kφ)·√D)]^(2/(2n+1)), D = 2r (the thesis prints 2n/(2n+1)).
pub fn static_sinkage(soil: &Soil, load_n: f64, radius_m: f64, width_m: f64) -> Result<f64> {
    check_wheel(load_n, radius_m, width_m)?;
    let n = check_soil_n(soil)?;
    let d = 2.0 * radius_m;
    let stiffness = soil.kc + width_m * soil.kphi;
    positive(format!("soil '{}': kc + b·kphi", soil.name), stiffness)?;
    let base = 3.0 * load_n / ((3.0 - n) * stiffness * d.sqrt());
    Ok(base.powf(2.0 / (2.0 * n + 1.0)))
}

/// Compaction resistance (3.10):
/// Rc = (3W/√D)^((2n+2)/(2n+1)) / [(3−n)^((2n+2)/(2n+1)) (n+1) b^(1/(2n+1)) (kc/b + kφ)^(1/(2n+1))].
pub fn compaction_resistance(soil: &Soil, load_n: f64, radius_m: f64, width_m: f64) -> Result<f64> {
    check_wheel(load_n, radius_m, width_m)?;
    let n = check_soil_n(soil)?;
    let d = 2.0 * radius_m;
    let k = soil.k_eq(width_m);
    positive(format!("soil '{}': kc/b + kphi", soil.name), k)?;
    let e = (2.0 * n + 2.0) / (2.0 * n + 1.0);
    let inv = 1.0 / (2.0 * n + 1.0);
    let num = (3.0 * load_n / d.sqrt()).powf(e);
    let den = (3.0 - n).powf(e) * (n + 1.0) * width_m.powf(inv) * k.powf(inv);
    Ok(num / den)
}

/// Bulldozing resistance (3.11): Rb = b (c·z·Kc + ½ z² γ Kγ), γ a weight density (N/m³),
/// Kc, Kγ from [`Soil::terzaghi`].
pub fn bulldozing_resistance(soil: &Soil, sinkage_m: f64, width_m: f64) -> Result<f64> {
    crate::error::non_negative("sinkage (m)", sinkage_m)?;
    positive("wheel width (m)", width_m)?;
    let (kpc, kpg) = soil.terzaghi();
    Ok(width_m
        * (soil.cohesion_pa * sinkage_m * kpc
            + 0.5 * sinkage_m * sinkage_m * soil.unit_weight_n_m3 * kpg))
}

/// Gravitational resistance per wheel (3.13): Rg = (M/Nw)·g·sin θ.
pub fn gravitational_resistance(
    mass_kg: f64,
    wheels: u32,
    gravity_m_s2: f64,
    slope_rad: f64,
) -> Result<f64> {
    positive("rover mass (kg)", mass_kg)?;
    positive("number of wheels", f64::from(wheels))?;
    positive("gravity (m/s^2)", gravity_m_s2)?;
    in_range("slope (rad)", slope_rad, -1.5, 1.5)?;
    Ok(mass_kg / f64::from(wheels) * gravity_m_s2 * slope_rad.sin())
}

/// All resistances of one wheel carrying `load_n`; `gravitational_n` comes from
/// [`gravitational_resistance`] (0 on flat ground).
pub fn resistances(
    soil: &Soil,
    load_n: f64,
    radius_m: f64,
    width_m: f64,
    gravitational_n: f64,
) -> Result<Resistances> {
    let z = static_sinkage(soil, load_n, radius_m, width_m)?;
    Ok(Resistances {
        sinkage_m: z,
        compaction_n: compaction_resistance(soil, load_n, radius_m, width_m)?,
        bulldozing_n: bulldozing_resistance(soil, z, width_m)?,
        gravitational_n,
    })
}

/// Driving power of one wheel (3.7–3.9): P = τ·ω/η with τ = R_total·r (3.8) and
/// ω = v/r (3.9), so P = R_total·v/η; η is the product η_ampli·η_motor·η_gearbox.
pub fn wheel_driving_power(
    total_resistance_n: f64,
    radius_m: f64,
    speed_m_s: f64,
    efficiency: f64,
) -> Result<f64> {
    if !total_resistance_n.is_finite() {
        return Err(Error::InvalidParameter {
            what: "total resistance (N)".into(),
            value: total_resistance_n,
            reason: "must be finite".into(),
        });
    }
    positive("wheel radius (m)", radius_m)?;
    crate::error::non_negative("rover speed (m/s)", speed_m_s)?;
    positive("drive efficiency", efficiency)?;
    in_range("drive efficiency", efficiency, 0.0, 1.0)?;
    let torque = total_resistance_n * radius_m;
    let omega = speed_m_s / radius_m;
    Ok(torque * omega / efficiency)
}

/// Total driving power (3.6): P_total = Nw·P_driving + P_payloads (no steering, 3.5→3.6).
pub fn total_driving_power(wheels: u32, wheel_power_w: f64, payload_power_w: f64) -> f64 {
    f64::from(wheels) * wheel_power_w + payload_power_w
}

/// Effective ground pressure (3.18): EGP = M·g / (Nw·r·b), Pa.
pub fn effective_ground_pressure(
    mass_kg: f64,
    gravity_m_s2: f64,
    wheels: u32,
    radius_m: f64,
    width_m: f64,
) -> Result<f64> {
    positive("rover mass (kg)", mass_kg)?;
    positive("gravity (m/s^2)", gravity_m_s2)?;
    positive("number of wheels", f64::from(wheels))?;
    positive("wheel radius (m)", radius_m)?;
    positive("wheel width (m)", width_m)?;
    Ok(mass_kg * gravity_m_s2 / (f64::from(wheels) * radius_m * width_m))
}
