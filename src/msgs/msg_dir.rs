//! `.msg` files read at run time (`record --msg-dir`): each definition's type name, text and
//! the message types its fields refer to, and the full `ros2msg` schema text rosbag2 writes
//! for it (the same layout as [`Definition::full_text`]).
//!
//! A folder is a package (`DIR/msg/*.msg`, the package name from `DIR/package.xml` or the
//! folder name) or holds packages (`DIR/<pkg>/msg/*.msg`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use super::{short_name, Definition, SCHEMA_SEPARATOR};
use crate::error::{Error, Result};

/// Field types that are not messages.
const PRIMITIVES: [&str; 17] = [
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
    "uint32", "int64", "uint64", "string", "wstring", "float", "double",
];

/// One definition: its text and the `pkg/msg/Type` names it refers to.
#[derive(Debug, Clone, PartialEq)]
pub struct MsgFile {
    pub text: String,
    pub dependencies: Vec<String>,
    /// Where it came from (None: built into this program).
    pub file: Option<PathBuf>,
}

/// Message definitions by `pkg/msg/Type`.
#[derive(Debug, Clone, Default)]
pub struct MsgLibrary {
    defs: BTreeMap<String, MsgFile>,
}

fn config_error(file: &Path, line: Option<usize>, msg: String) -> Error {
    Error::Config {
        file: file.to_path_buf(),
        line,
        msg,
    }
}

/// The message types a `.msg` text's fields use, resolved in package `pkg`; errors name the
/// line.
pub fn field_dependencies(file: &Path, pkg: &str, text: &str) -> Result<Vec<String>> {
    let mut deps = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or_default().trim();
        if line.is_empty() {
            continue;
        }
        let mut words = line.split_whitespace();
        let (Some(ty), Some(name)) = (words.next(), words.next()) else {
            return Err(config_error(
                file,
                Some(i + 1),
                format!("'{}' is not a field or constant (TYPE NAME)", raw.trim()),
            ));
        };
        // Constants (`TYPE NAME=VALUE`) are primitives.
        if line.contains('=') || name.is_empty() {
            continue;
        }
        let b = base(ty);
        if PRIMITIVES.contains(&b) {
            continue;
        }
        let full = match b.split('/').collect::<Vec<_>>().as_slice() {
            ["Header"] => "std_msgs/msg/Header".to_string(),
            [t] => format!("{pkg}/msg/{t}"),
            [p, t] => format!("{p}/msg/{t}"),
            [p, "msg", t] => format!("{p}/msg/{t}"),
            _ => {
                return Err(config_error(
                    file,
                    Some(i + 1),
                    format!("field type '{ty}' is not TYPE, PKG/TYPE or PKG/msg/TYPE"),
                ))
            }
        };
        if !deps.contains(&full) {
            deps.push(full);
        }
    }
    Ok(deps)
}

/// `float64[<=3]` → `float64`, `string<=10` → `string`.
fn base(ty: &str) -> &str {
    let t = ty.split('[').next().unwrap_or(ty);
    t.split("<=").next().unwrap_or(t)
}

fn package_name(dir: &Path) -> String {
    let from_xml = std::fs::read_to_string(dir.join("package.xml"))
        .ok()
        .and_then(|x| {
            let a = x.find("<name>")? + "<name>".len();
            let b = x[a..].find("</name>")? + a;
            Some(x[a..b].trim().to_string())
        })
        .filter(|n| !n.is_empty());
    from_xml.unwrap_or_else(|| {
        dir.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    })
}

impl MsgLibrary {
    /// A library holding `defs` and everything they depend on.
    pub fn with_builtin(defs: &[Definition]) -> MsgLibrary {
        let mut lib = MsgLibrary::default();
        for d in defs {
            for d in std::iter::once(*d).chain(d.all_dependencies()) {
                lib.defs.entry(d.ros_type.to_string()).or_insert(MsgFile {
                    text: d.text.to_string(),
                    dependencies: d
                        .dependencies
                        .iter()
                        .map(|f| f().ros_type.to_string())
                        .collect(),
                    file: None,
                });
            }
        }
        lib
    }

    /// Adds every `.msg` file under `dir` (a package or a folder of packages); returns the
    /// types added. A type already known from another file is an error naming both.
    pub fn add_dir(&mut self, dir: &Path) -> Result<Vec<String>> {
        let packages: Vec<PathBuf> = if dir.join("msg").is_dir() {
            vec![dir.to_path_buf()]
        } else {
            let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
                .map_err(|e| Error::io(dir, e))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.join("msg").is_dir())
                .collect();
            v.sort();
            v
        };
        if packages.is_empty() {
            return Err(config_error(
                dir,
                None,
                "has no msg/ folder and no packages with one (PKG/msg/*.msg)".into(),
            ));
        }
        let mut added = Vec::new();
        for pkg_dir in packages {
            let pkg = package_name(&pkg_dir);
            let msg = pkg_dir.join("msg");
            let mut files: Vec<PathBuf> = std::fs::read_dir(&msg)
                .map_err(|e| Error::io(&msg, e))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "msg"))
                .collect();
            files.sort();
            for f in files {
                let text = std::fs::read_to_string(&f).map_err(|e| Error::io(&f, e))?;
                let name = f
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default();
                let ros_type = format!("{pkg}/msg/{name}");
                let dependencies = field_dependencies(&f, &pkg, &text)?;
                if let Some(old) = self.defs.get(&ros_type) {
                    if let Some(old_file) = &old.file {
                        return Err(config_error(
                            &f,
                            None,
                            format!("{ros_type} is also defined in {}", old_file.display()),
                        ));
                    }
                }
                self.defs.insert(
                    ros_type.clone(),
                    MsgFile {
                        text,
                        dependencies,
                        file: Some(f),
                    },
                );
                added.push(ros_type);
            }
        }
        Ok(added)
    }

    /// Whether `ros_type` is defined.
    pub fn contains(&self, ros_type: &str) -> bool {
        self.defs.contains_key(ros_type)
    }

    /// Every defined type.
    pub fn types(&self) -> impl Iterator<Item = &str> {
        self.defs.keys().map(String::as_str)
    }

    /// The full `ros2msg` schema of `ros_type`: its text, then each dependency (depth first,
    /// sorted by name within a level, each once) after a line of 80 `=` and `MSG: pkg/Type`.
    /// A dependency that is not defined is an error naming the file that uses it.
    pub fn full_text(&self, ros_type: &str) -> Result<String> {
        let def = self.get(ros_type, None)?;
        let mut out = def.text.trim_end().to_string();
        let mut seen = BTreeSet::new();
        seen.insert(ros_type.to_string());
        let mut order = Vec::new();
        self.collect(ros_type, &mut seen, &mut order)?;
        for dep in order {
            let d = self.get(&dep, None)?;
            out.push('\n');
            out.push_str(SCHEMA_SEPARATOR);
            out.push_str("\nMSG: ");
            out.push_str(&short_name(&dep));
            out.push('\n');
            out.push_str(d.text.trim_end());
        }
        out.push('\n');
        Ok(out)
    }

    fn get(&self, ros_type: &str, used_by: Option<&MsgFile>) -> Result<&MsgFile> {
        self.defs.get(ros_type).ok_or_else(|| {
            let file = used_by
                .and_then(|u| u.file.clone())
                .unwrap_or_else(|| PathBuf::from("--msg-dir"));
            config_error(
                &file,
                None,
                format!("message type {ros_type} is not defined (add its package with --msg-dir)"),
            )
        })
    }

    fn collect(
        &self,
        ros_type: &str,
        seen: &mut BTreeSet<String>,
        out: &mut Vec<String>,
    ) -> Result<()> {
        let def = self.get(ros_type, None)?;
        let mut deps = def.dependencies.clone();
        deps.sort();
        for dep in deps {
            self.get(&dep, Some(def))?;
            if seen.insert(dep.clone()) {
                out.push(dep.clone());
                self.collect(&dep, seen, out)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msgs::{RosMessage, WheelState};

    #[test]
    fn field_types_resolve_in_their_package() {
        let text = "# c\nuint8 A=1\nstring S=\"x#y\"\nHeader header\nInner[] a\ngeometry_msgs/Point p\nfloat64[<=3] v\nstring<=5 s\npkg2/msg/T t\n";
        let d = field_dependencies(Path::new("x.msg"), "pkg", text).unwrap();
        assert_eq!(
            d,
            [
                "std_msgs/msg/Header",
                "pkg/msg/Inner",
                "geometry_msgs/msg/Point",
                "pkg2/msg/T"
            ]
        );
        let e = field_dependencies(Path::new("x.msg"), "pkg", "float64\n").unwrap_err();
        assert!(
            e.to_string().contains("x.msg") && e.to_string().contains('1'),
            "{e}"
        );
    }

    #[test]
    fn builtin_schemas_are_the_compiled_ones() {
        let lib = MsgLibrary::with_builtin(&[WheelState::definition()]);
        assert_eq!(
            lib.full_text(WheelState::ros_type()).unwrap(),
            WheelState::schema_text()
        );
        let e = lib.full_text("nope/msg/X").unwrap_err().to_string();
        assert!(e.contains("nope/msg/X"), "{e}");
    }
}
