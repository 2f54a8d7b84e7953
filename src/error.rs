//! The crate's error type: every variant names the file, key, field or topic at fault.

use std::path::PathBuf;

/// Errors raised by the library. Messages are meant for a rover engineer reading a terminal.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A numeric parameter is NaN, infinite or outside its physical range. Errors that are
    /// not about a number carry NaN as `value` and print without it ([`invalid_text`]).
    #[error("{}", invalid_text(what, *value, reason))]
    InvalidParameter {
        what: String,
        value: f64,
        reason: String,
    },
    /// A name (soil, scenario, course, …) that is not known.
    #[error("unknown {kind} '{name}' (known: {known})")]
    UnknownName {
        kind: &'static str,
        name: String,
        known: String,
    },
    /// A configuration file that cannot be parsed; `line` is 1-based where known.
    #[error("{}{}: {msg}", file.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
    Config {
        file: PathBuf,
        line: Option<usize>,
        msg: String,
    },
    /// A file that cannot be read or written.
    #[error("{}: {cause}", path.display())]
    Io {
        path: PathBuf,
        cause: std::io::Error,
    },
    /// A numerical solve that has no solution for the given inputs.
    #[error("{0}")]
    NoSolution(String),
    /// The rover tipped over during a run (a physical outcome, not a model failure).
    #[error("run stopped at t = {time_s:.3} s: the rover tipped over (pitch or bogie angle beyond 75°); the terrain is beyond its reach at this duty")]
    TippedOver { time_s: f64 },
    /// Work stopped because the caller cancelled it (e.g. a time budget ran out).
    #[error("cancelled: {0}")]
    Cancelled(String),
}

/// "what = value: reason", the value short (1e308, not 309 digits). NaN also stands for "no
/// number" in errors about text (a malformed `key=value`, a bad name): printed only when the
/// reason is a numeric check (it then says the value must be finite).
fn invalid_text(what: &str, value: f64, reason: &str) -> String {
    if value.is_nan() && !reason.contains("finite") {
        format!("{what}: {reason}")
    } else {
        format!("{what} = {}: {reason}", short_number(value))
    }
}

/// A number as a person would write it: plain, or in exponent form when very large or small.
pub fn short_number(v: f64) -> String {
    let a = v.abs();
    if v.is_finite() && a != 0.0 && !(1e-6..1e9).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Result alias for the library.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl Into<PathBuf>, cause: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            cause,
        }
    }

    /// A YAML parse error located in `file`, with serde_yaml's line when it has one.
    pub fn yaml(file: impl Into<PathBuf>, err: &serde_yaml::Error) -> Self {
        Error::Config {
            file: file.into(),
            line: err.location().map(|l| l.line()),
            msg: err.to_string(),
        }
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn positive(what: impl Into<String>, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            what: what.into(),
            value,
            reason: "must be a finite number greater than zero".into(),
        })
    }
}

/// Checks that `value` is finite and not negative.
pub fn non_negative(what: impl Into<String>, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            what: what.into(),
            value,
            reason: "must be a finite number, zero or greater".into(),
        })
    }
}

/// Checks that `value` is finite and within `[lo, hi]`.
pub fn in_range(what: impl Into<String>, value: f64, lo: f64, hi: f64) -> Result<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            what: what.into(),
            value,
            reason: format!("must be a finite number from {lo} to {hi}"),
        })
    }
}
