//! One vocabulary for the CLI, the configuration file and the FMU: every FMU parameter name
//! of the one variable table ([`crate::fmu::table::VARS`]) is accepted wherever a
//! configuration key is (`--set`, the `--config` file), as the name of the key it is bound
//! to, in that key's unit; the FMU input names `input.speed` (rad/s) and
//! `output.loadTorque` (N m) name the operating point. Unknown names get the nearest known
//! one ("did you mean"). [`mapping_markdown`] documents the mapping from the same table. A
//! system file of named items has its own table: its items' names (`gear.pinion.teeth`) are
//! resolved against it where `--set` takes its keys (`Config::with_overrides`).

use crate::fmu::table::{Bind, Input, VARS};

/// What an FMU name stands for in the configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Alias {
    /// The configuration key itself (same unit).
    Key(&'static str),
    /// Element `i` (0-based) of the array at the key.
    Element(&'static str, usize),
    /// `input.speed` in rad/s, written as `load.input_speed_rpm` in rpm.
    InputSpeedRadS,
    /// `drive`, the FMU's Integer code of the drive (1 = speed, 2 = torque), written as
    /// `simulation.drive` by its name.
    DriveCode,
}

/// The configuration meaning of FMU name `name`, if it has one.
pub fn resolve(name: &str) -> Option<Alias> {
    let v = VARS.iter().find(|v| v.spec.name == name)?;
    match v.bind {
        Bind::Config(k) => Some(Alias::Key(k)),
        Bind::ConfigArray(k, i) => Some(Alias::Element(k, i)),
        Bind::Boundary => Some(Alias::Key("boundary.torsion")),
        Bind::Drive => Some(Alias::DriveCode),
        Bind::Input(Input::Speed) => Some(Alias::InputSpeedRadS),
        Bind::Input(Input::LoadTorque) => Some(Alias::Key("load.output_torque_n_m")),
        _ => None,
    }
}

/// The configuration key that FMU name `name` writes (arrays: the array's key).
pub fn config_key_of(name: &str) -> Option<&'static str> {
    match resolve(name)? {
        Alias::Key(k) | Alias::Element(k, _) => Some(k),
        Alias::InputSpeedRadS => Some("load.input_speed_rpm"),
        Alias::DriveCode => Some("simulation.drive"),
    }
}

/// Every dotted key of a TOML tree (leaves, arrays as one leaf).
fn keys_of(prefix: &str, v: &toml::Value, out: &mut Vec<String>) {
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                keys_of(&key, x, out);
            }
        }
        _ => out.push(prefix.to_string()),
    }
}

/// Every name accepted as a key: the configuration keys, then the FMU names bound to them.
pub fn known_names() -> Vec<String> {
    let tree = toml::Value::try_from(super::Config::default()).expect("default serialises");
    let mut out = Vec::new();
    keys_of("", &tree, &mut out);
    out.extend(
        VARS.iter()
            .filter(|v| resolve(v.spec.name).is_some())
            .map(|v| v.spec.name.to_string()),
    );
    out
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = if ca == *cb {
                prev
            } else {
                1 + prev.min(row[j]).min(row[j + 1])
            };
            prev = cur;
        }
    }
    row[b.len()]
}

/// The known name nearest to `name`, when it is near enough to be a misspelling (edit
/// distance at most a third of the name, case ignored).
pub fn suggest(name: &str) -> Option<String> {
    let lower = name.to_lowercase();
    let (d, best) = known_names()
        .into_iter()
        .map(|k| (levenshtein(&lower, &k.to_lowercase()), k))
        .min_by_key(|(d, _)| *d)?;
    (d <= (name.chars().count() / 3).max(2)).then_some(best)
}

/// "unknown key X" with the suggestion, if any.
pub fn unknown_key_message(key: &str) -> String {
    match suggest(key) {
        Some(s) => format!("unknown key {key} (did you mean {s}?)"),
        None => format!("unknown key {key} (`gearbox config` lists the keys, `gearbox config --names` the FMU names)"),
    }
}

/// The mapping as a Markdown table: FMU name, configuration key, unit.
pub fn mapping_markdown() -> String {
    let mut s = String::from("| FMU name | configuration key | unit |\n|---|---|---|\n");
    for v in VARS.iter() {
        let Some(a) = resolve(v.spec.name) else {
            continue;
        };
        let key = match a {
            Alias::Key(k) => k.to_string(),
            Alias::Element(k, i) => format!("{k}[{i}] (element {}, 1-based)", i + 1),
            Alias::InputSpeedRadS => {
                "load.input_speed_rpm (value in rad/s, converted to rpm)".into()
            }
            Alias::DriveCode => format!(
                "simulation.drive (value the code {}, written as the name)",
                super::Drive::codes_text()
            ),
        };
        s.push_str(&format!(
            "| `{}` | `{}` | {} |\n",
            v.spec.name,
            key,
            v.spec.unit.unwrap_or("-")
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmu_names_resolve_to_their_keys() {
        assert_eq!(
            resolve("stage1.mesh.stiffness"),
            Some(Alias::Key("mesh.stage1.stiffness_n_per_m"))
        );
        assert_eq!(
            resolve("stage2.te.amplitude[2]"),
            Some(Alias::Element("mesh.stage2.te_amplitudes_m", 1))
        );
        assert_eq!(resolve("stage1.meshForce"), None);
        assert_eq!(resolve("drive"), Some(Alias::DriveCode));
        assert_eq!(config_key_of("drive"), Some("simulation.drive"));
    }

    /// `drive` takes the FMU's Integer code and writes `simulation.drive` by its name.
    #[test]
    fn the_drive_code_writes_the_drive_by_name() {
        use crate::config::{Config, Drive};
        for d in Drive::ALL {
            let c = Config::default()
                .with_overrides(&[format!("drive={}", d.code()).as_str()])
                .unwrap();
            assert_eq!(c.simulation.drive, d);
        }
        for bad in ["drive=3", "drive=0", "drive=\"torque\""] {
            let e = Config::default()
                .with_overrides(&[bad])
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("drive = ") && e.contains("must be 1 = speed, 2 = torque"),
                "{e}"
            );
        }
    }

    #[test]
    fn misspellings_get_the_nearest_name() {
        assert_eq!(
            suggest("mesh.stage1.stifness_n_per_m").as_deref(),
            Some("mesh.stage1.stiffness_n_per_m")
        );
        assert_eq!(
            suggest("stage1.mesh.stifnes").as_deref(),
            Some("stage1.mesh.stiffness")
        );
        assert_eq!(suggest("completely.different.thing"), None);
    }
}
