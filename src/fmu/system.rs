//! The system an FMU instance simulates: the system file packed in the archive as
//! `resources/system.toml` ([`SYSTEM_FILE`]), or the paper's gearbox when the archive has
//! none. A system file is a configuration file (`--config`) with two optional top-level keys
//! of its own: `name` (the model's name: the FMU's `modelIdentifier`, made a C identifier) and
//! `description` (the model description's one paragraph; generated from the items when not
//! given). [`FmuSystem`] holds what the archive and every instance of it share: the
//! configuration, the generated variable table and the GUID, a hash of the system.
//!
//! Each system is generated once per process and kept ([`from_text`]): the model
//! descriptions and the layer need its table for the life of the library.

use super::table::Table;
use crate::config::Config;
use crate::error::{Error, Result};
use crate::fmi::description::ModelInfo;
use crate::gearbox::Gearbox;
use std::path::Path;
use std::sync::{Mutex, OnceLock};

/// The system file's name inside the archive's `resources/`.
pub const SYSTEM_FILE: &str = "system.toml";

/// The paper's gearbox as a system file (`systems/paper.toml`): the FMU's system when the
/// archive has no system file.
pub const PAPER_TEXT: &str = include_str!("../../systems/paper.toml");

/// What the archive and the instances of one system share.
#[derive(Debug)]
pub struct FmuSystem {
    /// `modelIdentifier`: the shared library's and the archive's name.
    pub model_identifier: &'static str,
    /// GUID (FMI 2) / instantiation token (FMI 3): a hash of the name, the configuration and
    /// the table ([`guid_of`]).
    pub guid: &'static str,
    /// The model description's paragraph.
    pub summary: &'static str,
    /// The configuration the file describes (keys not written keep the paper's values).
    pub config: Config,
    /// The variable table generated from the system.
    pub table: Table,
    /// The system file's text, as packed.
    pub text: &'static str,
    /// Counts of the items: shafts, gears, meshes, bearings.
    pub items: [usize; 4],
    /// Names of the meshes, in system order.
    pub meshes: Vec<String>,
    /// Mesh cycles per input revolution of each mesh (-).
    pub cycles_per_input_rev: Vec<f64>,
    /// Each shaft's name and rotation sense relative to the input shaft (+1 or -1).
    pub shafts: Vec<(String, f64)>,
    /// Input speed over output speed (-).
    pub overall_ratio: f64,
}

impl FmuSystem {
    /// What the model descriptions are written from.
    pub fn info(&'static self) -> ModelInfo {
        ModelInfo::new(
            self.model_identifier,
            self.guid,
            self.summary,
            &self.table.specs,
        )
        .units(&super::description::UNITS)
        .default_experiment([
            super::description::DEFAULT_START_S,
            super::description::DEFAULT_STOP_S,
            super::description::DEFAULT_STEP_S,
        ])
        .generated_by(crate::fmi::generated_by!("gearbox", "src/fmu/table.rs"))
    }
}

/// A system file's own keys and its configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemFile {
    /// `name`, if written.
    pub name: Option<String>,
    /// `description`, if written.
    pub description: Option<String>,
    /// The configuration (the text without `name` and `description`).
    pub config: Config,
}

/// Reads a system file's text; `origin` names it in errors. `name` and `description` must be
/// one-line strings at the top of the file; the rest is a configuration file.
pub fn parse(text: &str, origin: &str) -> Result<SystemFile> {
    let table: toml::Table = match text.parse() {
        Ok(t) => t,
        // the configuration's reader gives the one-line syntax error with its place
        Err(e) => {
            return Err(Config::from_toml_str(text, origin)
                .err()
                .unwrap_or_else(|| Error::Config(format!("{origin}: {e}"))))
        }
    };
    let mut lines: Vec<&str> = text.lines().collect();
    let mut own = [None, None];
    for (slot, key) in own.iter_mut().zip(["name", "description"]) {
        let Some(v) = table.get(key) else { continue };
        let s = v
            .as_str()
            .ok_or_else(|| Error::invalid(format!("{origin}: {key}"), v, "must be a string"))?;
        let line = crate::config::overrides::line_of(text, key)
            .filter(|&l| {
                let t = lines[l - 1].trim_start();
                t.starts_with(key) && toml_one_line(t, key, s)
            })
            .ok_or_else(|| {
                Error::invalid(
                    format!("{origin}: {key}"),
                    v,
                    "must be written on one line before the first [section], as key = \"...\"",
                )
            })?;
        lines[line - 1] = "";
        *slot = Some(s.to_string());
    }
    let rest = lines.join("\n");
    let config = Config::from_toml_str(&rest, origin)?;
    let [name, description] = own;
    Ok(SystemFile {
        name,
        description,
        config,
    })
}

/// `line` (trimmed at the start) is `key = value` with the value `s` complete on it.
fn toml_one_line(line: &str, key: &str, s: &str) -> bool {
    let t: std::result::Result<toml::Table, _> = line.parse();
    matches!(t, Ok(t) if t.len() == 1 && t.get(key).and_then(|v| v.as_str()) == Some(s))
}

/// `name` as a C identifier (letters, digits and `_`; not starting with a digit): every
/// other character becomes `_`. An empty name is refused.
pub fn identifier(name: &str) -> Result<String> {
    let mut id: String = name
        .trim()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if id.trim_matches('_').is_empty() {
        return Err(Error::invalid(
            "name",
            format!("{name:?}"),
            "must contain a letter or a digit (it becomes the FMU's model identifier)",
        ));
    }
    if id.starts_with(|c: char| c.is_ascii_digit()) {
        id.insert(0, '_');
    }
    Ok(id)
}

/// FNV-1a 128 of `bytes`.
fn fnv1a_128(bytes: &[u8]) -> u128 {
    let mut h: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    for &b in bytes {
        h = (h ^ u128::from(b)).wrapping_mul(0x0000_0000_0100_0000_0000_0000_0000_013b);
    }
    h
}

/// The GUID of a system: FNV-1a 128 of its model identifier, its whole configuration (as
/// TOML, every key) and its table's fingerprint, written as `{8-4-4-4-12}` hex digits. Two
/// archives of one system share it; any change of a value, a name or the table changes it.
pub fn guid_of(identifier: &str, config: &Config, table: &Table) -> Result<String> {
    let toml = toml::to_string(config)
        .map_err(|e| Error::Config(format!("configuration not serialised: {e}")))?;
    let text = format!("{identifier}\n{toml}\n{:016x}", table.fingerprint());
    let h = format!("{:032x}", fnv1a_128(text.as_bytes()));
    Ok(format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..]
    ))
}

/// The description of a system whose file has none: its items and what the FMU does.
fn generated_summary(gb: &Gearbox) -> String {
    let t = &gb.train;
    let names = |v: Vec<&str>| v.join(", ");
    format!(
        "Finite-element dynamic model of a parallel-axis spur gear train: {} shafts ({}), {} gears, \
         {} gear meshes ({}) with time-varying mesh stiffness and transmission error, {} bearings, \
         Rayleigh damping, Newmark time integration. Speed drive: input.speed prescribed at the \
         input end, drive.inputTorque the torque needed; torque drive: input.torque applied, \
         shaft.{}.speed integrated. output.loadTorque acts at the output end in both. Overall \
         ratio {:.4}.",
        gb.system.shafts.len(),
        names(gb.system.shafts.iter().map(|s| s.name.as_str()).collect()),
        gb.system.gears.len(),
        t.meshes.len(),
        names(t.meshes.iter().map(|m| m.name.as_str()).collect()),
        t.bearings.len(),
        gb.system.shafts[t.input_end.shaft].name,
        t.overall_ratio,
    )
}

/// Builds the system of a file's text (not cached); `fallback_name` names it when the file
/// has no `name`, and is then written as the first line of the text the archive packs
/// (`name = "..."`), so that an instance, which reads only that text, builds the same model
/// identifier and GUID.
pub fn build(text: &str, origin: &str, fallback_name: &str) -> Result<FmuSystem> {
    let file = parse(text, origin)?;
    let named;
    let text = match file.name {
        Some(_) => text,
        None => {
            named = with_name(text, fallback_name);
            named.as_str()
        }
    };
    let model_identifier = identifier(file.name.as_deref().unwrap_or(fallback_name))?;
    let gearbox = Gearbox::new(&file.config)?;
    let table = Table::generate(&gearbox)?;
    let guid = guid_of(&model_identifier, &file.config, &table)?;
    let summary = match file.description {
        Some(d) => d,
        None => generated_summary(&gearbox),
    };
    let intern = super::table::intern_text;
    Ok(FmuSystem {
        model_identifier: intern(&model_identifier),
        guid: intern(&guid),
        summary: intern(&summary),
        config: file.config,
        table,
        text: intern(text),
        items: [
            gearbox.system.shafts.len(),
            gearbox.system.gears.len(),
            gearbox.train.meshes.len(),
            gearbox.train.bearings.len(),
        ],
        meshes: gearbox
            .train
            .meshes
            .iter()
            .map(|m| m.name.clone())
            .collect(),
        cycles_per_input_rev: gearbox
            .train
            .meshes
            .iter()
            .map(|m| m.cycles_per_input_rev)
            .collect(),
        shafts: gearbox
            .train
            .shafts
            .iter()
            .map(|s| (s.name.clone(), s.sense))
            .collect(),
        overall_ratio: gearbox.train.overall_ratio,
    })
}

/// `text` with `name = "NAME"` as its first line.
fn with_name(text: &str, name: &str) -> String {
    format!("name = {}\n{text}", toml::Value::String(name.to_string()))
}

/// The systems built so far in this process, by the text of their file.
static BUILT: Mutex<Vec<&'static FmuSystem>> = Mutex::new(Vec::new());

/// The system of a file's text, built once per process and text.
pub fn from_text(text: &str, origin: &str, fallback_name: &str) -> Result<&'static FmuSystem> {
    // a file without `name` is kept with the fallback name written in (see `build`)
    let named = with_name(text, fallback_name);
    let text_of = |s: &FmuSystem| s.text == text || s.text == named;
    if let Some(s) = BUILT
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .iter()
        .find(|s| text_of(s))
    {
        return Ok(s);
    }
    // built outside the lock (a gearbox takes a while); a race builds it twice and keeps the
    // first (the other is dropped, nothing is left unreachable)
    let built = build(text, origin, fallback_name)?;
    let mut all = BUILT.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(s) = all.iter().find(|s| text_of(s)) {
        return Ok(s);
    }
    let built: &'static FmuSystem = Box::leak(Box::new(built));
    all.push(built);
    Ok(built)
}

/// The paper's gearbox (`systems/paper.toml`).
pub fn paper() -> &'static FmuSystem {
    static PAPER: OnceLock<&'static FmuSystem> = OnceLock::new();
    PAPER.get_or_init(|| {
        from_text(PAPER_TEXT, "systems/paper.toml", super::MODEL_IDENTIFIER)
            .expect("the paper's system file is valid")
    })
}

/// The system of an instance whose archive's resources are at `resources`: its
/// `system.toml`, or the paper's when there is none. Errors are one line naming the file.
pub fn from_resources(resources: Option<&Path>) -> Result<&'static FmuSystem> {
    let Some(file) = resources
        .map(|r| r.join(SYSTEM_FILE))
        .filter(|f| f.is_file())
    else {
        return Ok(paper());
    };
    let text = std::fs::read_to_string(&file).map_err(|e| Error::Io {
        path: format!("resources/{SYSTEM_FILE}"),
        message: e.to_string(),
    })?;
    from_text(
        &text,
        &format!("resources/{SYSTEM_FILE}"),
        super::MODEL_IDENTIFIER,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identifiers_of_names() {
        assert_eq!(identifier("TwoStageGearbox").unwrap(), "TwoStageGearbox");
        assert_eq!(
            identifier("three-stage reducer").unwrap(),
            "three_stage_reducer"
        );
        assert_eq!(identifier("3 stages").unwrap(), "_3_stages");
        let e = identifier(" -- ").unwrap_err().to_string();
        assert!(e.starts_with("name = \" -- \""), "{e}");
    }

    #[test]
    fn name_and_description_are_the_files_own_keys() {
        let f = parse(
            "name = \"Reducer A\"\ndescription = \"one line\"\n[load]\ninput_speed_rpm = 900.0\n",
            "f.toml",
        )
        .unwrap();
        assert_eq!(f.name.as_deref(), Some("Reducer A"));
        assert_eq!(f.description.as_deref(), Some("one line"));
        assert_eq!(f.config.load.input_speed_rpm, 900.0);
        let e = parse("name = 3\n", "f.toml").unwrap_err().to_string();
        assert!(
            e.contains("name = 3") && e.contains("must be a string"),
            "{e}"
        );
        // an unknown key is the configuration's error, with its line
        let e = parse("name = \"x\"\n[load]\nspeed = 1\n", "f.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("load.speed"), "{e}");
    }

    /// The GUID follows every value: another output torque gives another GUID, the same
    /// text the same system (built once).
    #[test]
    fn guid_is_a_hash_of_the_system() {
        let a = from_text("[load]\noutput_torque_n_m = 80.0\n", "a", "A").unwrap();
        let b = from_text("[load]\noutput_torque_n_m = 80.0\n", "a", "A").unwrap();
        assert!(std::ptr::eq(a, b));
        assert_ne!(a.guid, paper().guid);
        assert_eq!(a.model_identifier, "A");
        assert_eq!(a.guid.len(), 38);
        let c = build("[load]\noutput_torque_n_m = 80.0\n", "a", "B").unwrap();
        assert_ne!(c.guid, a.guid, "the name is part of the system");
        // the fallback name is written into the text the archive packs: an instance, which
        // has only that text (and another fallback), builds the same system
        assert!(a.text.starts_with("name = \"A\"\n"), "{}", a.text);
        let instance = build(a.text, "resources/system.toml", "Other").unwrap();
        assert_eq!(
            (instance.model_identifier, instance.guid),
            (a.model_identifier, a.guid)
        );
    }
}
