//! Optimisation scenarios (thesis Table 3.1 with soil Table 3.2 and weights Table 3.3) as YAML.
//!
//! Built-ins are `config/scenarios/{urc,curiosity}.yaml`, compiled in; any other scenario is read
//! from a file. Unknown keys are rejected with their line; every number is checked.

use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use std::path::{Path, PathBuf};

use crate::error::{in_range, non_negative, positive, Error, Result};
use crate::physics::soil::Soil;

/// Weighing factors of the objective (3.19), thesis Table 3.3.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Weights {
    /// w_p: normalises the driving power (W).
    pub w_p: f64,
    /// w_egp: normalises the effective ground pressure (Pa).
    pub w_egp: f64,
    /// w1 in [0, 1]: relative importance of power against ground pressure.
    pub w1: f64,
}

/// Obstacle geometry of the trafficability constraints (3.1–3.3) and the wheel spacing rule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trafficability {
    /// Vertical step h of case 1, Fig 3.8 and (3.1), m.
    pub step_height_m: f64,
    /// Obstacle height h of case 2, Fig 3.9 and (3.2), m.
    pub obstacle_height_m: f64,
    /// Obstacle width w of case 2, (3.3): x2 ≥ w + 2r, m.
    pub obstacle_width_m: f64,
    /// c/r, where c is the steering-motor mounting length above the front and rear wheels
    /// (Fig 3.7; the thesis takes c = r): adjacent wheel centres are at least 2r + c apart.
    #[serde(default = "default_mount")]
    pub motor_mount_over_radius: f64,
}

fn default_mount() -> f64 {
    1.0
}

/// Search bounds of the wheel dimensions, `[min, max]` in m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bounds {
    pub radius_m: [f64; 2],
    pub width_m: [f64; 2],
}

/// Where the scenario's soil comes from: a built-in name or file path, or an inline soil.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SoilSpec {
    /// A built-in soil name or a path (relative paths are relative to the scenario file).
    Named(String),
    /// The soil's parameters written in the scenario itself.
    Inline(Box<Soil>),
}

impl<'de> Deserialize<'de> for SoilSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct SpecVisitor;
        impl<'de> Visitor<'de> for SpecVisitor {
            type Value = SoilSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a soil name, a path to a soil file, or a soil mapping")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> std::result::Result<SoilSpec, E> {
                Ok(SoilSpec::Named(v.to_string()))
            }
            fn visit_map<A: MapAccess<'de>>(
                self,
                map: A,
            ) -> std::result::Result<SoilSpec, A::Error> {
                // Deserialising through the same deserializer keeps serde_yaml's line numbers.
                Soil::deserialize(de::value::MapAccessDeserializer::new(map))
                    .map(|s| SoilSpec::Inline(Box::new(s)))
            }
        }
        d.deserialize_any(SpecVisitor)
    }
}

/// One optimisation scenario: rover, soil, weights, obstacles and bounds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    pub name: String,
    /// Nw, independently driven wheels.
    pub wheels: u32,
    /// V_rover, m/s.
    pub speed_m_s: f64,
    /// η = η_ampli·η_motor·η_gearbox (3.7).
    pub efficiency: f64,
    /// L_rover: upper bound of x1 + x2 + 2r, m.
    pub max_length_m: f64,
    /// Rover mass, kg (Table 3.1 calls it W_rover).
    pub mass_kg: f64,
    /// g, m/s².
    pub gravity_m_s2: f64,
    /// Slope θ of (3.13), degrees (0: the flat ground of §3.3.1).
    #[serde(default)]
    pub slope_deg: f64,
    /// P_payloads of (3.6), W.
    #[serde(default)]
    pub payload_power_w: f64,
    pub soil: SoilSpec,
    pub weights: Weights,
    pub trafficability: Trafficability,
    pub bounds: Bounds,
}

/// A validated scenario with its soil resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    pub spec: ScenarioFile,
    pub soil: Soil,
}

const BUILTIN: [(&str, &str); 2] = [
    ("urc", include_str!("../../config/scenarios/urc.yaml")),
    (
        "curiosity",
        include_str!("../../config/scenarios/curiosity.yaml"),
    ),
];

impl Scenario {
    /// Names of the built-in scenarios (thesis Table 3.1).
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTIN.iter().map(|(n, _)| *n).collect()
    }

    /// A built-in scenario by name: `urc` or `curiosity`.
    pub fn builtin(name: &str) -> Result<Scenario> {
        match BUILTIN.iter().find(|(n, _)| *n == name) {
            Some((n, text)) => Scenario::from_yaml_str(
                text,
                Path::new(&format!("config/scenarios/{n}.yaml")),
                None,
            ),
            None => Err(Error::UnknownName {
                kind: "scenario",
                name: name.to_string(),
                known: Scenario::builtin_names().join(", "),
            }),
        }
    }

    /// A built-in name, or else a path to a scenario YAML file.
    pub fn resolve(name_or_path: &str) -> Result<Scenario> {
        let path = Path::new(name_or_path);
        if Scenario::builtin_names().contains(&name_or_path) {
            Scenario::builtin(name_or_path)
        } else if path.extension().is_some() || path.exists() {
            Scenario::from_file(path)
        } else {
            Scenario::builtin(name_or_path)
        }
    }

    /// Reads, validates and resolves a scenario file.
    pub fn from_file(path: &Path) -> Result<Scenario> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Scenario::from_yaml_str(&text, path, path.parent())
    }

    /// Parses scenario YAML; `origin` names it in errors, `base` anchors relative soil paths.
    pub fn from_yaml_str(text: &str, origin: &Path, base: Option<&Path>) -> Result<Scenario> {
        let spec: ScenarioFile =
            serde_yaml::from_str(text).map_err(|e| Error::yaml_in(origin, text, &e))?;
        let in_file = |e: Error| Error::Config {
            file: origin.to_path_buf(),
            line: None,
            msg: e.to_string(),
        };
        spec.validate().map_err(in_file)?;
        let soil = match &spec.soil {
            SoilSpec::Inline(s) => {
                s.validate().map_err(in_file)?;
                (**s).clone()
            }
            SoilSpec::Named(name) => {
                if Soil::builtin_names().contains(&name.as_str()) {
                    Soil::builtin(name)?
                } else {
                    let p = PathBuf::from(name);
                    let p = match base {
                        Some(b) if p.is_relative() => b.join(p),
                        _ => p,
                    };
                    Soil::resolve(&p.to_string_lossy()).map_err(in_file)?
                }
            }
        };
        Ok(Scenario { spec, soil })
    }
}

impl ScenarioFile {
    /// Checks every field for NaN, sign and range; errors name the scenario and the key.
    pub fn validate(&self) -> Result<()> {
        let w = |k: &str| format!("scenario '{}': {k}", self.name);
        if self.wheels == 0 {
            return Err(Error::InvalidParameter {
                what: w("wheels"),
                value: 0.0,
                reason: "must be at least 1".into(),
            });
        }
        non_negative(w("speed_m_s"), self.speed_m_s)?;
        positive(w("efficiency"), self.efficiency)?;
        in_range(w("efficiency"), self.efficiency, 0.0, 1.0)?;
        positive(w("max_length_m"), self.max_length_m)?;
        positive(w("mass_kg"), self.mass_kg)?;
        positive(w("gravity_m_s2"), self.gravity_m_s2)?;
        in_range(w("slope_deg"), self.slope_deg, -60.0, 60.0)?;
        non_negative(w("payload_power_w"), self.payload_power_w)?;
        positive(w("weights.w_p"), self.weights.w_p)?;
        positive(w("weights.w_egp"), self.weights.w_egp)?;
        in_range(w("weights.w1"), self.weights.w1, 0.0, 1.0)?;
        let t = &self.trafficability;
        non_negative(w("trafficability.step_height_m"), t.step_height_m)?;
        non_negative(w("trafficability.obstacle_height_m"), t.obstacle_height_m)?;
        non_negative(w("trafficability.obstacle_width_m"), t.obstacle_width_m)?;
        non_negative(
            w("trafficability.motor_mount_over_radius"),
            t.motor_mount_over_radius,
        )?;
        for (key, [lo, hi]) in [
            ("bounds.radius_m", self.bounds.radius_m),
            ("bounds.width_m", self.bounds.width_m),
        ] {
            positive(w(&format!("{key}[0]")), lo)?;
            positive(w(&format!("{key}[1]")), hi)?;
            if hi <= lo {
                return Err(Error::InvalidParameter {
                    what: w(&format!("{key}[1]")),
                    value: hi,
                    reason: format!("must be greater than {key}[0] = {lo}"),
                });
            }
        }
        Ok(())
    }
}
