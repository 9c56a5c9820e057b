//! The configuration the FMU's variable values describe ([`build_config`]): each parameter
//! written onto its configuration key, array elements gathered, the torsional boundary chosen
//! for the drive; errors name the FMU variable, its value and the rule ([`model_error`]).

use super::table::{Bind, Input, Table, Var};
use super::InitialInputs;
use crate::config::{Config, Drive};
use crate::error::Error;
use crate::fmi::table::{real_of, start_value};
use crate::fmi::variables::Value;
use crate::fmi::ModelError;
use std::path::Path;

/// The entry of `table` bound to configuration key `key` (first array element for arrays).
pub fn var_for_key<'t>(table: &'t Table, key: &str) -> Option<&'t Var> {
    table.vars.iter().find(|v| match v.bind {
        Bind::Config(k) | Bind::ConfigDerived(k) | Bind::ConfigArray(k, _) => k == key,
        Bind::Boundary => key == "boundary.torsion",
        Bind::Drive => key == "simulation.drive",
        _ => false,
    })
}

/// The table entry bound to configuration key `key` given the current `values`: for an array
/// key, the one element changed from its start value when there is exactly one.
pub(super) fn var_for_key_in<'t>(table: &'t Table, key: &str, values: &[Value]) -> Option<&'t Var> {
    let bound: Vec<(usize, &'t Var)> = table
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.bind, Bind::ConfigArray(k, _) if k == key))
        .collect();
    let changed: Vec<&'t Var> = bound
        .iter()
        .filter(|(i, v)| {
            values
                .get(*i)
                .is_some_and(|x| !x.same_bits(&start_value(&v.spec)))
        })
        .map(|(_, v)| *v)
        .collect();
    match changed.as_slice() {
        [one] => Some(one),
        _ => var_for_key(table, key),
    }
}

/// A library error as a model error that names the FMU variable, its value and the rule.
pub(super) fn model_error(table: &Table, e: Error, what: &str, values: &[Value]) -> ModelError {
    match e {
        Error::InvalidParameter { key, value, rule } => match var_for_key_in(table, &key, values) {
            Some(v) => ModelError::invalid_value(
                v.spec.name,
                value,
                &format!("{rule} (configuration key {key})"),
            ),
            None => ModelError::invalid_value(&key, value, &rule),
        },
        other => ModelError::new(format!("{what}: {other}")),
    }
}

pub(super) fn toml_text(v: &Value) -> String {
    match v {
        Value::Real(x) => format!("{x:?}"),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => toml::Value::String(s.clone()).to_string(),
    }
}

pub(super) fn string_of(v: &Value) -> &str {
    match v {
        Value::String(s) => s,
        _ => "",
    }
}

/// Current value of an input.
pub(super) fn input_value(table: &Table, values: &[Value], which: Input) -> f64 {
    real_of(&values[table.input_index(which)])
}

/// The configuration that the parameter values `values` (order of `table`) and the initial
/// inputs describe, written onto the system's configuration `base`. Errors name the FMU
/// variable, its value and the rule.
pub fn build_config(
    table: &Table,
    base: &Config,
    values: &[Value],
    init: InitialInputs,
    resources: Option<&Path>,
) -> Result<Config, ModelError> {
    // (`key=value` override, its variable, the value as the user gave it)
    let mut sets: Vec<(String, &Var, String)> = Vec::new();
    // array key -> its (element index, variable, value)
    type Elements<'t, 'v> = Vec<(usize, &'t Var, &'v Value)>;
    let mut arrays: Vec<(&'static str, Elements)> = Vec::new();
    let mut boundary = "auto".to_string();
    // the drive's Integer code (`drive`), its variable
    let mut drive_code: Option<(i32, &Var)> = None;
    for (var, value) in table.vars.iter().zip(values) {
        match var.bind {
            // left for the build to derive unless set
            Bind::ConfigDerived(_) if value.same_bits(&start_value(&var.spec)) => {}
            Bind::Config(key) | Bind::ConfigDerived(key) => {
                let text = match value {
                    Value::String(s) if key.ends_with(".table_file") && !s.is_empty() => {
                        let p = Path::new(s);
                        let full = match resources {
                            Some(r) if p.is_relative() => r.join(p),
                            _ => p.to_path_buf(),
                        };
                        toml_text(&Value::String(full.display().to_string()))
                    }
                    _ => toml_text(value),
                };
                sets.push((format!("{key}={text}"), var, value.to_string()));
            }
            Bind::ConfigArray(key, i) => match arrays.iter_mut().find(|(k, _)| *k == key) {
                Some((_, items)) => items.push((i, var, value)),
                None => arrays.push((key, vec![(i, var, value)])),
            },
            Bind::Boundary => boundary = string_of(value).to_string(),
            Bind::Drive => {
                if let Value::Integer(code) = value {
                    drive_code = Some((*code, var));
                }
            }
            Bind::Input(_) | Bind::Output(_) | Bind::EnergyAccounting => {}
        }
    }
    // Transmission-error harmonics: drop the zero-amplitude ones after the last non-zero.
    let te_len = |amp_key: &str| -> usize {
        arrays
            .iter()
            .find(|(k, _)| *k == amp_key)
            .map(|(_, items)| {
                items
                    .iter()
                    .filter(|(_, _, v)| real_of(v) != 0.0)
                    .map(|(i, _, _)| i + 1)
                    .max()
                    .unwrap_or(1)
            })
            .unwrap_or(1)
    };
    for (key, items) in &arrays {
        let len = if let Some(stage) = key.strip_suffix(".te_amplitudes_m") {
            te_len(&format!("{stage}.te_amplitudes_m"))
        } else if let Some(stage) = key.strip_suffix(".te_phases_deg") {
            te_len(&format!("{stage}.te_amplitudes_m"))
        } else {
            items.len()
        };
        let mut sorted = items.clone();
        sorted.sort_by_key(|(i, _, _)| *i);
        let parts: Vec<String> = sorted
            .iter()
            .take(len)
            .map(|(_, _, v)| toml_text(v))
            .collect();
        let shown: Vec<String> = sorted
            .iter()
            .take(len)
            .map(|(_, _, v)| v.to_string())
            .collect();
        // name the element that was changed from its start value, if only one was
        let changed: Vec<&Var> = sorted
            .iter()
            .filter(|(_, var, v)| !v.same_bits(&start_value(&var.spec)))
            .map(|(_, var, _)| *var)
            .collect();
        let named = match changed.as_slice() {
            [one] => one,
            _ => sorted[0].1,
        };
        sets.push((
            format!("{key}=[{}]", parts.join(", ")),
            named,
            format!("[{}]", shown.join(", ")),
        ));
    }
    let drive = match drive_code {
        Some((code, var)) => {
            let d = Drive::from_code(code).ok_or_else(|| {
                ModelError::invalid_value(
                    var.spec.name,
                    code,
                    &format!("must be {}", Drive::codes_text()),
                )
            })?;
            sets.push((
                format!("simulation.drive=\"{}\"", d.name()),
                var,
                code.to_string(),
            ));
            d
        }
        None => base.simulation.drive,
    };
    let torsion = match (drive, boundary.as_str()) {
        (Drive::Speed, "auto" | "input_held") => "input_held",
        (Drive::Torque, "auto") => "inertias",
        (Drive::Torque, b @ ("free" | "inertias")) => b,
        (_, b) => {
            return Err(ModelError::invalid_value(
                "boundary.torsion",
                format!("{b:?}"),
                &format!(
                    "must be auto or, with drive = {} ({}), {}",
                    drive.code(),
                    drive.name(),
                    if drive == Drive::Speed {
                        "input_held (the input follows the prescribed speed, the load torque acts at the output)"
                    } else {
                        "free or inertias (the rigid rotation is integrated)"
                    }
                ),
            ))
        }
    };
    let var_boundary = table
        .vars
        .iter()
        .find(|v| v.bind == Bind::Boundary)
        .expect("in the table");
    sets.push((
        format!("boundary.torsion=\"{torsion}\""),
        var_boundary,
        format!("{boundary:?}"),
    ));
    let speed_var = &table.vars[table.input_index(Input::Speed)];
    let load_var = &table.vars[table.input_index(Input::LoadTorque)];
    if !(init.speed.is_finite() && init.speed >= 0.0) {
        return Err(ModelError::invalid_value(
            speed_var.spec.name,
            init.speed,
            "must be finite and >= 0 rad/s when initialisation ends (the static start solution runs at this nominal speed)",
        ));
    }
    sets.push((
        format!(
            "load.input_speed_rpm={:?}",
            init.speed * 30.0 / std::f64::consts::PI
        ),
        speed_var,
        init.speed.to_string(),
    ));
    sets.push((
        format!("load.output_torque_n_m={:?}", init.load_torque),
        load_var,
        init.load_torque.to_string(),
    ));
    let all: Vec<&str> = sets.iter().map(|(s, _, _)| s.as_str()).collect();
    base.with_overrides(&all).map_err(|e| {
        // Find the one assignment that fails on its own, to name its variable.
        for (set, var, shown) in &sets {
            if let Err(single) = base.with_overrides(&[set.as_str()]) {
                let rule = match single {
                    // a negative value of an unsigned key: its rule, without the key
                    Error::InvalidParameter { rule, .. } => rule,
                    Error::Config(m) => m,
                    other => other.to_string(),
                };
                return ModelError::invalid_value(var.spec.name, shown, &rule);
            }
        }
        model_error(table, e, "configuration not built", values)
    })
}
