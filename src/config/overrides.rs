//! Loading a configuration file and applying `--set key=value` overrides.
//!
//! Both work on the TOML tree of the default configuration, so that every key a user writes
//! is checked against the known keys and types before deserialisation, and errors name the
//! key (and the line of the file).

use super::Config;
use crate::error::{Error, Result};
use crate::excitation::ltca::ManufacturingErrors;
use crate::excitation::ExcitationError;
use toml::Value;

fn type_name(v: &Value) -> &'static str {
    match v {
        Value::String(_) => "a string",
        Value::Integer(_) => "an integer",
        Value::Float(_) => "a number",
        Value::Boolean(_) => "a boolean",
        Value::Datetime(_) => "a date",
        Value::Array(_) => "an array",
        Value::Table(_) => "a table",
    }
}

/// Line (1-based) of the header `[section]` in a TOML text.
fn line_of_section(text: &str, section: &str) -> Option<usize> {
    text.lines()
        .position(|l| l.trim() == format!("[{section}]"))
        .map(|i| i + 1)
}

/// Line (1-based) of `key` in a TOML text, found by following `[section]` headers; best effort.
pub fn line_of(text: &str, key: &str) -> Option<usize> {
    let (section, leaf) = key.rsplit_once('.').unwrap_or(("", key));
    let mut current = String::new();
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if let Some(h) = l.strip_prefix('[').and_then(|r| r.strip_suffix(']')) {
            current = h.trim().to_string();
            continue;
        }
        if let Some((k, _)) = l.split_once('=') {
            let k = k.trim();
            let full = if current.is_empty() {
                k.to_string()
            } else {
                format!("{current}.{k}")
            };
            if full == key || (current == section && k == leaf) {
                return Some(i + 1);
            }
        }
    }
    None
}

/// The rule a negative value breaks at an integer key of the configuration (every integer of
/// the configuration is a count, an index, a class or a seed, none negative): the model's own
/// rule where it has one for the whole range (the ISO 1328-1 class of the pitch deviations,
/// taken from the check of the class), else that it is an integer >= 0.
pub fn unsigned_rule(key: &str) -> String {
    let own = if key.ends_with(".errors.accuracy_grade") {
        let beyond = ManufacturingErrors {
            accuracy_grade: u32::MAX,
            ..Default::default()
        };
        match beyond.validate(u32::MAX) {
            Err(ExcitationError::Invalid { rule, .. }) => Some(rule),
            _ => None,
        }
    } else {
        None
    };
    own.unwrap_or_else(|| "must be an integer >= 0".to_string())
}

/// Whether `new` puts a negative integer where `old` holds integers (a value or an array).
fn negative_integer(old: &Value, new: &Value) -> bool {
    match (old, new) {
        (Value::Integer(_), Value::Integer(n)) => *n < 0,
        (Value::Array(a), Value::Array(b)) if a.iter().all(Value::is_integer) => {
            b.iter().any(|v| v.as_integer().is_some_and(|n| n < 0))
        }
        _ => false,
    }
}

fn exists(base: &Value, key: &str) -> bool {
    let mut slot = base;
    for part in key.split('.') {
        match slot {
            Value::Table(t) => match t.get(part) {
                Some(v) => slot = v,
                None => return false,
            },
            _ => return false,
        }
    }
    true
}

/// Puts `new` at `key` of `base`, checking that the key exists and the type matches. A key
/// that is an FMU variable name ([`super::names`]) writes the configuration key it stands
/// for; an unknown key gets the nearest known name.
fn assign(base: &mut Value, key: &str, new: Value, line: Option<usize>) -> Result<()> {
    let at = |msg: String| match line {
        Some(l) => Error::Config(format!("line {l}: {msg}")),
        None => Error::Config(msg),
    };
    use super::names::{resolve, unknown_key_message, Alias};
    // the FMU's drive code (`names::resolve` maps "drive" to it; not looked up here, where
    // the paper's own system file is read before the FMU's table exists)
    if key == "drive" {
        let drive = match new {
            Value::Integer(c) => i32::try_from(c).ok().and_then(super::Drive::from_code),
            _ => None,
        };
        return match drive {
            Some(d) => assign(
                base,
                "simulation.drive",
                Value::String(d.name().into()),
                line,
            ),
            None => Err(at(format!(
                "{key} = {new}: must be {} (the FMU's code; simulation.drive takes the names)",
                super::Drive::codes_text()
            ))),
        };
    }
    if !exists(base, key) {
        return match resolve(key) {
            Some(Alias::Key(k)) => assign(base, k, new, line),
            Some(Alias::InputSpeedRadS) => {
                let w = match new {
                    Value::Float(x) => x,
                    Value::Integer(i) => i as f64,
                    other => {
                        return Err(at(format!(
                            "{key} = {other}: expected a number (rad/s), got {}",
                            type_name(&other)
                        )))
                    }
                };
                assign(
                    base,
                    "load.input_speed_rpm",
                    Value::Float(w * 30.0 / std::f64::consts::PI),
                    line,
                )
            }
            Some(Alias::Element(k, i)) => {
                let Some(Value::Array(mut items)) = get(base, k).cloned() else {
                    return Err(at(format!("{key}: {k} is not an array")));
                };
                let filler = match items.first() {
                    Some(Value::Float(_)) | None => Value::Float(0.0),
                    Some(other) => other.clone(),
                };
                if items.len() <= i {
                    items.resize(i + 1, filler);
                }
                let new = match (&items[i], new) {
                    (Value::Float(_), Value::Integer(n)) => Value::Float(n as f64),
                    (_, v) => v,
                };
                if std::mem::discriminant(&items[i]) != std::mem::discriminant(&new) {
                    return Err(at(format!(
                        "{key} = {new}: expected {}, got {}",
                        type_name(&items[i]),
                        type_name(&new)
                    )));
                }
                items[i] = new;
                let len = items.len();
                assign(base, k, Value::Array(items), line)?;
                // a transmission-error harmonic needs its amplitude and its phase
                let sibling = k
                    .strip_suffix(".te_amplitudes_m")
                    .map(|s| format!("{s}.te_phases_deg"))
                    .or_else(|| {
                        k.strip_suffix(".te_phases_deg")
                            .map(|s| format!("{s}.te_amplitudes_m"))
                    });
                if let Some(sib) = sibling {
                    if let Some(Value::Array(mut other)) = get(base, &sib).cloned() {
                        if other.len() < len {
                            other.resize(len, Value::Float(0.0));
                            assign(base, &sib, Value::Array(other), line)?;
                        }
                    }
                }
                Ok(())
            }
            // (the drive code is assigned above)
            Some(Alias::DriveCode) | None => Err(at(unknown_key_message(key))),
        };
    }
    let mut slot = &mut *base;
    for part in key.split('.') {
        slot = match slot {
            Value::Table(t) => t
                .get_mut(part)
                .ok_or_else(|| at(super::names::unknown_key_message(key)))?,
            _ => return Err(at(super::names::unknown_key_message(key))),
        };
    }
    let new = match (&*slot, new) {
        (Value::Float(_), Value::Integer(i)) => Value::Float(i as f64),
        (_, v) => v,
    };
    if negative_integer(slot, &new) {
        // named here with the model's rule rather than by the type of the field later
        let rule = match new {
            Value::Array(_) => format!("every element {}", unsigned_rule(key)),
            _ => unsigned_rule(key),
        };
        let e = Error::invalid(key, &new, rule);
        return Err(match line {
            Some(l) => Error::Config(format!("line {l}: {e}")),
            None => e,
        });
    }
    let same_kind = std::mem::discriminant(&*slot) == std::mem::discriminant(&new);
    if !same_kind {
        return Err(at(format!(
            "{key} = {new}: expected {}, got {}",
            type_name(slot),
            type_name(&new)
        )));
    }
    if let (Value::Table(_), _) = (&*slot, &new) {
        return Err(at(format!("{key} is a section, not a value")));
    }
    *slot = new;
    Ok(())
}

/// The value at dotted `key` of a TOML table, if there.
pub fn get_value<'a>(table: &'a toml::Table, key: &str) -> Option<&'a Value> {
    let (head, rest) = key.split_once('.').unwrap_or((key, ""));
    let v = table.get(head)?;
    if rest.is_empty() {
        Some(v)
    } else {
        get(v, rest)
    }
}

fn get<'a>(base: &'a Value, key: &str) -> Option<&'a Value> {
    let mut slot = base;
    for part in key.split('.') {
        slot = slot.as_table()?.get(part)?;
    }
    Some(slot)
}

fn merge(base: &mut Value, prefix: &str, file: &toml::Table, text: &str) -> Result<()> {
    for (k, v) in file {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            Value::Table(t) => merge(base, &key, t, text)?,
            _ => assign(base, &key, v.clone(), line_of(text, &key))?,
        }
    }
    Ok(())
}

fn finish(tree: Value) -> Result<Config> {
    tree.try_into::<Config>()
        .map_err(|e| Error::Config(e.to_string().trim().replace('\n', " ")))
}

impl Config {
    /// Parses a configuration text on top of the defaults (keys not written keep their
    /// default). `origin` names the file in errors.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Config> {
        let file: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            // one line: "line L, column C: message" (the TOML error's snippet is left out)
            let at = e.span().map(|span| {
                let before = &text[..span.start.min(text.len())];
                let line = before.matches('\n').count() + 1;
                let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
                format!("line {line}, column {column}: ")
            });
            let near = e
                .span()
                .and_then(|span| text.get(span))
                .map(str::trim)
                .filter(|t| !t.is_empty() && t.len() <= 60 && !t.contains('\n'))
                .map(|t| format!(" (at {t:?})"))
                .unwrap_or_default();
            Error::Config(format!(
                "{origin}: TOML syntax error at {}{}{near}",
                at.unwrap_or_default(),
                e.message().trim().replace('\n', " ")
            ))
        })?;
        for (k, v) in &file {
            let item = super::items::ITEM_KEYS.contains(&k.as_str()) && k != "drive";
            if item && !v.is_array() {
                let single = k.strip_suffix('s').unwrap_or(k);
                return Err(Error::Config(format!(
                    "{origin}: {}unknown key {k} as a section: did you mean [{single}]? (a system file writes its items as arrays of tables, [[{k}]])",
                    line_of_section(text, k).map(|l| format!("line {l}: ")).unwrap_or_default()
                )));
            }
        }
        super::items::check_coexistence(&file)?;
        let mut tree = Value::try_from(Config::default()).expect("default serialises");
        let (items, layout): (toml::Table, toml::Table) = file
            .into_iter()
            .partition(|(k, _)| super::items::ITEM_KEYS.contains(&k.as_str()));
        merge(&mut tree, "", &layout, text)
            .map_err(|e| Error::Config(format!("{origin}: {}", strip(e))))?;
        if let Value::Table(t) = &mut tree {
            t.extend(items);
        }
        finish(tree).map_err(|e| Error::Config(format!("{origin}: {}", strip(e))))
    }

    /// Reads a configuration file.
    pub fn load(path: &std::path::Path) -> Result<Config> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Config::from_toml_str(&text, &path.display().to_string())
    }

    /// Applies overrides `key=value` (dotted keys of the file; the value is a TOML value,
    /// or a bare word taken as a string): `mesh.stage1.stiffness_n_per_m=2.4e8`.
    pub fn with_overrides<S: AsRef<str>>(&self, sets: &[S]) -> Result<Config> {
        let mut tree = Value::try_from(self).expect("configuration serialises");
        for s in sets {
            let s = s.as_ref();
            let (key, raw) = s
                .split_once('=')
                .ok_or_else(|| Error::Config(format!("--set {s}: expected key=value")))?;
            let (key, raw) = (key.trim(), raw.trim());
            let resolved = self.item_variable_key(key);
            let key = resolved.as_deref().unwrap_or(key);
            let value = format!("v = {raw}")
                .parse::<toml::Table>()
                .ok()
                .and_then(|mut t| t.remove("v"))
                .unwrap_or_else(|| Value::String(raw.to_string()));
            let head = key.split('.').next().unwrap_or("");
            if super::items::ITEM_KEYS.contains(&head) && head != "drive" {
                assign_item(&mut tree, key, value)?;
                continue;
            }
            // `drive.<field>`: the system file's [drive] item; `drive` alone: the FMU's drive code
            if head == "drive" && key != "drive" {
                assign_drive(&mut tree, key, value)?;
                continue;
            }
            let has_items = tree
                .as_table()
                .is_some_and(|t| super::items::ITEM_KEYS.iter().any(|k| t.contains_key(*k)));
            if has_items
                && super::items::LAYOUT_SECTIONS.contains(&head)
                && !super::items::LAYOUT_OPTIONS.contains(&key)
            {
                return Err(Error::invalid(
                    key,
                    raw,
                    "the configuration describes its own train with item arrays: the paper layout's sections shaft, gear, mesh, bearing do not apply (set the item's key, e.g. meshes.<name>.stiffness_n_per_m)",
                ));
            }
            assign(&mut tree, key, value, None).map_err(|e| match e {
                // key = value: rule, complete as it is
                e @ Error::InvalidParameter { .. } => e,
                e => Error::Config(format!("--set: {}", strip(e))),
            })?;
        }
        finish(tree)
    }
}

impl Config {
    /// The item key that FMU variable name `name` of this system file's FMU is bound to
    /// (`gear.pinion.teeth` -> `gears.pinion.teeth`, `stage.te.amplitude[1]` ->
    /// `meshes.stage.te_amplitudes_m[0]`), in that key's unit: the FMU's names are accepted
    /// wherever the item keys are. `None` for a paper-layout configuration, a name that is a
    /// configuration key already or no variable of the system's table (and when the system does
    /// not build: the key's own error then says why).
    fn item_variable_key(&self, name: &str) -> Option<String> {
        let head = name.split('.').next().unwrap_or("");
        let item_head = ["shaft", "gear", "bearing", "coupling"].contains(&head)
            || self.meshes.iter().any(|m| m.name == head);
        if !self.has_items() || !item_head || super::items::LAYOUT_OPTIONS.contains(&name) {
            return None;
        }
        let gearbox = crate::gearbox::Gearbox::new(self).ok()?;
        let table = crate::fmu::table::Table::generate(&gearbox).ok()?;
        use crate::fmu::table::Bind;
        match table.by_name(name)?.bind {
            Bind::Config(k) | Bind::ConfigDerived(k) => Some(k.to_string()),
            Bind::ConfigArray(k, i) => Some(format!("{k}[{i}]")),
            _ => None,
        }
    }
}

/// `--set kind.<name>.field[.sub][i].leaf=value` on an item array of a system file: the item
/// by its name, then tables and `[i]` array elements; the value replaces or adds the leaf
/// (the item's type then checks it).
fn assign_item(tree: &mut Value, key: &str, value: Value) -> Result<()> {
    let bad = |rule: String| Error::Config(format!("--set {key}: {rule}"));
    let mut parts = key.splitn(3, '.');
    let kind = parts.next().unwrap_or("");
    let (Some(name), Some(path)) = (parts.next(), parts.next()) else {
        return Err(bad(format!("expected {kind}.<name>.<field>")));
    };
    let Some(Value::Array(items)) = tree.as_table_mut().and_then(|t| t.get_mut(kind)) else {
        return Err(bad(format!(
            "the configuration has no [[{kind}]] items (the paper layout's keys are shaft.*, gear.*, mesh.*, bearing.*)"
        )));
    };
    let names: Vec<String> = items
        .iter()
        .filter_map(|i| i.get("name").and_then(Value::as_str).map(String::from))
        .collect();
    let Some(item) = items
        .iter_mut()
        .find(|i| i.get("name").and_then(Value::as_str) == Some(name))
    else {
        return Err(Error::invalid(
            format!("{kind}.{name}"),
            format!("{name:?}"),
            format!("no item of that name in [[{kind}]] ({})", names.join(", ")),
        ));
    };
    let mut slot = item;
    let segments: Vec<&str> = path.split('.').collect();
    for (n, seg) in segments.iter().enumerate() {
        let (field, index) = match seg.split_once('[') {
            Some((f, rest)) => {
                let i: usize = rest
                    .strip_suffix(']')
                    .and_then(|r| r.parse().ok())
                    .ok_or_else(|| bad(format!("{seg}: expected field[index]")))?;
                (f, Some(i))
            }
            None => (*seg, None),
        };
        let last = n + 1 == segments.len();
        let table = slot
            .as_table_mut()
            .ok_or_else(|| bad(format!("{field} is not inside a table")))?;
        if last && index.is_none() {
            let new = match (table.get(field), value) {
                (Some(Value::Float(_)), Value::Integer(i)) => Value::Float(i as f64),
                (_, v) => v,
            };
            table.insert(field.to_string(), new);
            return Ok(());
        }
        if !table.contains_key(field) {
            return Err(bad(format!("the item has no {field}")));
        }
        slot = table.get_mut(field).expect("checked");
        if let Some(i) = index {
            let arr = slot
                .as_array_mut()
                .ok_or_else(|| bad(format!("{field} is not an array")))?;
            let len = arr.len();
            slot = arr
                .get_mut(i)
                .ok_or_else(|| bad(format!("{field}[{i}]: it has {len} element(s)")))?;
            if last {
                *slot = match (&*slot, value) {
                    (Value::Float(_), Value::Integer(i)) => Value::Float(i as f64),
                    (_, v) => v,
                };
                return Ok(());
            }
        }
    }
    Ok(())
}

/// `--set drive.<field>=value` in a system file.
fn assign_drive(tree: &mut Value, key: &str, value: Value) -> Result<()> {
    let field = key.strip_prefix("drive.").unwrap_or("");
    let t = tree.as_table_mut().expect("the configuration is a table");
    if !t.contains_key("shafts") {
        return Err(Error::Config(format!(
            "--set {key}: [drive] belongs to a system file with [[shafts]] items"
        )));
    }
    let drive = t
        .entry("drive")
        .or_insert_with(|| Value::Table(toml::Table::new()));
    drive
        .as_table_mut()
        .ok_or_else(|| Error::Config(format!("--set {key}: drive is not a table")))?
        .insert(field.to_string(), value);
    Ok(())
}

fn strip(e: Error) -> String {
    match e {
        Error::Config(m) => m,
        other => other.to_string(),
    }
}
