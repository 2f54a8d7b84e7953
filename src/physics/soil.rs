//! Soil parameters (thesis Tables 3.2 and 4.3) and the built-in soils.
//!
//! A soil file is YAML with the keys of [`Soil`]; unknown keys are rejected so that a typo
//! is reported with its line. The built-in soils are the files in `config/soils/`, compiled in.

use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::OnceLock;

use crate::error::{in_range, non_negative, positive, Error, Result};

/// Terramechanics parameters of one soil, all SI (Table 3.2 prints kPa; we store Pa).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Soil {
    /// Label used in messages and the look-up table, e.g. `dry_sand`.
    pub name: String,
    /// Sinkage exponent n (4.2), dimensionless.
    pub n: f64,
    /// Cohesive modulus kc (4.2), Pa·m^(1−n) (N/m^(n+1)).
    pub kc: f64,
    /// Frictional modulus kφ (4.2), Pa/m^n (N/m^(n+2)).
    pub kphi: f64,
    /// Cohesion c (4.11), Pa.
    pub cohesion_pa: f64,
    /// Internal friction angle φ (4.11), degrees.
    pub friction_angle_deg: f64,
    /// Shear deformation modulus K (4.11), m.
    pub shear_modulus_m: f64,
    /// Unit weight γ (3.11), N/m³ (a weight density, not a mass density).
    pub unit_weight_n_m3: f64,
    /// θm = (a0 + a1·s)·θf (4.10).
    #[serde(default = "default_a0")]
    pub a0: f64,
    /// θm = (a0 + a1·s)·θf (4.10).
    #[serde(default = "default_a1")]
    pub a1: f64,
    /// Rear-to-front sinkage ratio λ (4.8); 0 puts the exit angle at the vertical.
    #[serde(default = "default_lambda")]
    pub lambda: f64,
    /// Terzaghi cohesive bulldozing factor Kc (3.11); derived from φ when absent.
    #[serde(default)]
    pub kpc: Option<f64>,
    /// Terzaghi frictional bulldozing factor Kγ (3.11); derived from φ when absent.
    #[serde(default)]
    pub kpgamma: Option<f64>,
    /// Where the numbers come from (free text).
    #[serde(default)]
    pub source: String,
}

fn default_a0() -> f64 {
    0.4
}
fn default_a1() -> f64 {
    0.1
}
fn default_lambda() -> f64 {
    1.0
}

/// The YAML texts of the built-in soils, in listing order.
const BUILTIN: [(&str, &str); 4] = [
    ("dry_sand", include_str!("../../config/soils/dry_sand.yaml")),
    (
        "sandy_loam",
        include_str!("../../config/soils/sandy_loam.yaml"),
    ),
    (
        "clayey_soil",
        include_str!("../../config/soils/clayey_soil.yaml"),
    ),
    (
        "mars_simulant",
        include_str!("../../config/soils/mars_simulant.yaml"),
    ),
];

fn parse_builtin(i: usize) -> Result<Soil> {
    let (name, text) = BUILTIN[i % BUILTIN.len()];
    Soil::from_yaml_str(text, Path::new(&format!("config/soils/{name}.yaml")))
}

/// The built-in soils parsed once per process (a replay asks for one per terrain message).
fn parsed_builtins() -> &'static [Option<Soil>] {
    static PARSED: OnceLock<Vec<Option<Soil>>> = OnceLock::new();
    PARSED.get_or_init(|| (0..BUILTIN.len()).map(|i| parse_builtin(i).ok()).collect())
}

/// Soil parameters estimated on the rover (what a `TerrainClass` message carries): the
/// Bekker–Wong (4.1–4.2) and Janosi (4.3) parameters, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoilEstimate {
    pub n: f64,
    pub kc: f64,
    pub kphi: f64,
    pub cohesion_pa: f64,
    pub friction_angle_deg: f64,
    pub shear_modulus_m: f64,
    pub unit_weight_n_m3: f64,
}

impl Soil {
    /// The bits of every parameter the rolling contact (4.2–4.14) depends on: the key of
    /// caches of contact tables and of on-demand simulations (two soils equal here give
    /// the same wheel forces).
    pub fn contact_bits(&self) -> [u64; 9] {
        [
            self.n.to_bits(),
            self.kc.to_bits(),
            self.kphi.to_bits(),
            self.cohesion_pa.to_bits(),
            self.friction_angle_deg.to_bits(),
            self.shear_modulus_m.to_bits(),
            self.a0.to_bits(),
            self.a1.to_bits(),
            self.lambda.to_bits(),
        ]
    }

    /// The soil an estimate stands for, named `estimated:LABEL` (`estimated:unknown`
    /// without a label), with the crate's defaults for what an estimate does not carry
    /// (θm of 4.10: a0 = 0.4, a1 = 0.1; λ of 4.8: 1; no Reece kpc/kpγ). The one rule for
    /// every estimate (message check, controller, replay ground): it must pass
    /// [`Soil::validate`].
    pub fn from_estimate(label: &str, e: &SoilEstimate) -> Result<Soil> {
        let label = if label.is_empty() { "unknown" } else { label };
        let soil = Soil {
            name: format!("estimated:{label}"),
            n: e.n,
            kc: e.kc,
            kphi: e.kphi,
            cohesion_pa: e.cohesion_pa,
            friction_angle_deg: e.friction_angle_deg,
            shear_modulus_m: e.shear_modulus_m,
            unit_weight_n_m3: e.unit_weight_n_m3,
            a0: 0.4,
            a1: 0.1,
            lambda: 1.0,
            kpc: None,
            kpgamma: None,
            source: "estimated soil parameters from terrain_class".into(),
        };
        soil.validate()?;
        Ok(soil)
    }

    /// Names of the built-in soils.
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTIN.iter().map(|(n, _)| *n).collect()
    }

    /// All built-in soils, validated.
    pub fn builtins() -> Result<Vec<Soil>> {
        BUILTIN.iter().map(|(name, _)| Soil::builtin(name)).collect()
    }

    /// A built-in soil by name (`dry_sand`, `sandy_loam`, `clayey_soil`, `mars_simulant`).
    pub fn builtin(name: &str) -> Result<Soil> {
        match BUILTIN.iter().position(|(n, _)| *n == name) {
            Some(i) => match parsed_builtins().get(i) {
                Some(Some(soil)) => Ok(soil.clone()),
                // Not parsed: parse again for the error.
                _ => parse_builtin(i),
            },
            None => Err(Error::UnknownName {
                kind: "soil",
                name: name.to_string(),
                known: Soil::builtin_names().join(", "),
            }),
        }
    }

    /// A built-in name, or else a path to a soil YAML file.
    pub fn resolve(name_or_path: &str) -> Result<Soil> {
        let path = Path::new(name_or_path);
        if Soil::builtin_names().contains(&name_or_path) {
            Soil::builtin(name_or_path)
        } else if path.extension().is_some() || path.exists() {
            Soil::from_file(path)
        } else {
            Soil::builtin(name_or_path)
        }
    }

    /// Reads and validates a soil file.
    pub fn from_file(path: &Path) -> Result<Soil> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Soil::from_yaml_str(&text, path)
    }

    /// Parses and validates soil YAML; `origin` names the source in errors.
    pub fn from_yaml_str(text: &str, origin: &Path) -> Result<Soil> {
        let soil: Soil =
            serde_yaml::from_str(text).map_err(|e| Error::yaml_in(origin, text, &e))?;
        soil.validate().map_err(|e| Error::Config {
            file: origin.to_path_buf(),
            line: None,
            msg: e.to_string(),
        })?;
        Ok(soil)
    }

    /// Checks every parameter for NaN, sign and physical range.
    pub fn validate(&self) -> Result<()> {
        let w = |k: &str| format!("soil '{}': {k}", self.name);
        in_range(w("n"), self.n, 0.05, 2.5)?;
        non_negative(w("kc"), self.kc)?;
        non_negative(w("kphi"), self.kphi)?;
        if self.kc + self.kphi <= 0.0 {
            return Err(Error::InvalidParameter {
                what: w("kc + kphi"),
                value: self.kc + self.kphi,
                reason: "the soil must resist sinkage (kc or kphi greater than zero)".into(),
            });
        }
        non_negative(w("cohesion_pa"), self.cohesion_pa)?;
        in_range(w("friction_angle_deg"), self.friction_angle_deg, 0.0, 60.0)?;
        positive(w("shear_modulus_m"), self.shear_modulus_m)?;
        non_negative(w("unit_weight_n_m3"), self.unit_weight_n_m3)?;
        in_range(w("a0"), self.a0, 0.0, 1.0)?;
        in_range(w("a1"), self.a1, -1.0, 1.0)?;
        in_range(w("lambda"), self.lambda, 0.0, 2.0)?;
        if let Some(k) = self.kpc {
            non_negative(w("kpc"), k)?;
        }
        if let Some(k) = self.kpgamma {
            non_negative(w("kpgamma"), k)?;
        }
        Ok(())
    }

    /// φ in radians.
    pub fn friction_angle_rad(&self) -> f64 {
        self.friction_angle_deg.to_radians()
    }

    /// Pressure–sinkage modulus k = kc/b + kφ for a plate (wheel) of width `b` (4.2).
    pub fn k_eq(&self, width_m: f64) -> f64 {
        self.kc / width_m + self.kphi
    }

    /// Terzaghi factors (Kc, Kγ) for bulldozing (3.11): the file's values, or else
    /// Kγ = (2Nγ/tanφ + 1)·cos²φ and Kc = (Nc − tanφ)·cos²φ from Terzaghi's bearing-capacity
    /// factors Nq = e^(π tanφ)·tan²(45°+φ/2), Nc = (Nq − 1)/tanφ, Nγ = 2(Nq + 1)tanφ.
    pub fn terzaghi(&self) -> (f64, f64) {
        let phi = self.friction_angle_rad();
        let t = phi.tan().max(1e-9);
        let c2 = phi.cos().powi(2);
        let nq = (std::f64::consts::PI * t).exp()
            * (std::f64::consts::FRAC_PI_4 + phi / 2.0).tan().powi(2);
        let nc = (nq - 1.0) / t;
        let ng = 2.0 * (nq + 1.0) * t;
        let kc = self.kpc.unwrap_or((nc - t) * c2);
        let kg = self.kpgamma.unwrap_or((2.0 * ng / t + 1.0) * c2);
        (kc, kg)
    }
}
