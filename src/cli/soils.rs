//! `wheel-reconfig soils`: the built-in soils with their parameters and units.

use serde::Serialize;

use super::output::{print_json, print_table};
use crate::physics::Soil;

/// Arguments of `soils`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object `{"soils": [...]}` instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// One soil with unit-suffixed field names (SI).
#[derive(Debug, Serialize)]
pub struct SoilRow {
    pub name: String,
    /// Sinkage exponent n (dimensionless).
    pub n: f64,
    /// kc in Pa·m^(1−n) = N/m^(n+1).
    pub kc_n_per_m_pow_n_plus_1: f64,
    /// kφ in Pa/m^n = N/m^(n+2).
    pub kphi_n_per_m_pow_n_plus_2: f64,
    pub cohesion_pa: f64,
    pub friction_angle_deg: f64,
    pub shear_modulus_m: f64,
    pub unit_weight_n_per_m3: f64,
    pub a0: f64,
    pub a1: f64,
    pub lambda: f64,
    pub terzaghi_kc: f64,
    pub terzaghi_kgamma: f64,
    pub source: String,
}

impl From<&Soil> for SoilRow {
    fn from(s: &Soil) -> Self {
        let (kc, kg) = s.terzaghi();
        SoilRow {
            name: s.name.clone(),
            n: s.n,
            kc_n_per_m_pow_n_plus_1: s.kc,
            kphi_n_per_m_pow_n_plus_2: s.kphi,
            cohesion_pa: s.cohesion_pa,
            friction_angle_deg: s.friction_angle_deg,
            shear_modulus_m: s.shear_modulus_m,
            unit_weight_n_per_m3: s.unit_weight_n_m3,
            a0: s.a0,
            a1: s.a1,
            lambda: s.lambda,
            terzaghi_kc: kc,
            terzaghi_kgamma: kg,
            source: s.source.clone(),
        }
    }
}

#[derive(Debug, Serialize)]
struct SoilList {
    soils: Vec<SoilRow>,
}

/// Runs `soils`.
pub fn run(args: &Args) -> anyhow::Result<()> {
    let soils: Vec<SoilRow> = Soil::builtins()?.iter().map(SoilRow::from).collect();
    if args.json {
        return print_json(&SoilList { soils });
    }
    let header = [
        "name",
        "n",
        "kc [N/m^(n+1)]",
        "kphi [N/m^(n+2)]",
        "c [Pa]",
        "phi [deg]",
        "K [m]",
        "gamma [N/m^3]",
        "a0",
        "a1",
        "lambda",
        "Kc",
        "Kgamma",
    ];
    let rows: Vec<Vec<String>> = soils
        .iter()
        .map(|s| {
            vec![
                s.name.clone(),
                format!("{}", s.n),
                format!("{}", s.kc_n_per_m_pow_n_plus_1),
                format!("{}", s.kphi_n_per_m_pow_n_plus_2),
                format!("{}", s.cohesion_pa),
                format!("{}", s.friction_angle_deg),
                format!("{}", s.shear_modulus_m),
                format!("{}", s.unit_weight_n_per_m3),
                format!("{}", s.a0),
                format!("{}", s.a1),
                format!("{}", s.lambda),
                format!("{:.2}", s.terzaghi_kc),
                format!("{:.2}", s.terzaghi_kgamma),
            ]
        })
        .collect();
    print_table(&header, &rows);
    Ok(())
}
