//! A run driven by input signals the way a co-simulation master drives the FMU, without the
//! FMI layer: a table of input speed (rad/s), input torque (N m) and load torque (N m) over
//! time (s), read from CSV, linearly interpolated, sampled at every communication point
//! t_k = k h and held over [t_k, t_k + h) (at a discontinuity, two rows with the same time, the
//! value after it). This is what FMPy's `simulate_fmu` does with an input file, so the
//! histories of [`run_scheduled`] are the reference an FMU re-simulation is checked against.

use super::run::{summarise, Histories, RunResult};
use super::simulation::{Simulation, Tunables};
use crate::config::{Config, Drive};
use crate::error::{Error, Result};
use crate::fmi::input_table::{BadInput, Columns, InputTable};
use crate::gearbox::Gearbox;

/// One input of the gearbox a schedule can drive.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// Input shaft speed (rad/s): prescribed in speed drive, ignored in torque drive.
    Speed,
    /// Input torque (N m): applied in torque drive, ignored in speed drive.
    Torque,
    /// Output load torque (N m).
    LoadTorque,
}

impl Input {
    /// The input a CSV column names: the FMU variable name or the unit-suffixed name.
    fn from_column(name: &str) -> Option<Input> {
        match name {
            "input.speed" | "input_speed_rad_s" => Some(Input::Speed),
            "input.torque" | "input_torque_n_m" => Some(Input::Torque),
            "output.loadTorque" | "load_torque_n_m" => Some(Input::LoadTorque),
            _ => None,
        }
    }
}

/// The columns a gearbox input table may have.
const COLUMNS: Columns<Input> = Columns {
    signal: Input::from_column,
    rule: "must be one of input.speed, input.torque, output.loadTorque \
           (or input_speed_rad_s, input_torque_n_m, load_torque_n_m)",
    repeated: "names an input a second time",
};

fn bad(e: BadInput) -> Error {
    Error::invalid(e.what, e.value, e.rule)
}

/// Piecewise-linear input signals over time (rad/s, N m), read by the FMI framework's
/// input-table reader ([`InputTable`]), the same one the drive uses.
#[derive(Debug, Clone, PartialEq)]
pub struct InputSchedule(InputTable<Input>);

impl InputSchedule {
    /// Parses CSV text: a header with `time` (or `time_s`) first, then any of `input.speed` /
    /// `input_speed_rad_s` (rad/s), `input.torque` / `input_torque_n_m` (N m),
    /// `output.loadTorque` / `load_torque_n_m` (N m); names may be double-quoted. `what` names
    /// the source in errors.
    pub fn parse(text: &str, what: &str) -> Result<InputSchedule> {
        InputTable::parse(text, what, &COLUMNS)
            .map(InputSchedule)
            .map_err(bad)
    }

    /// Reads and parses a CSV file.
    pub fn load(path: &std::path::Path) -> Result<InputSchedule> {
        InputTable::load(path, &COLUMNS)
            .map(InputSchedule)
            .map_err(bad)
    }

    /// The scheduled inputs, in column order.
    pub fn inputs(&self) -> Vec<Input> {
        self.0.signals()
    }

    /// Value of `input` at `t` (s), or None when the schedule has no such column (see
    /// [`InputTable::value`]).
    pub fn value(&self, input: Input, t: f64) -> Option<f64> {
        self.0.value(input, t)
    }

    /// Smallest and largest value of `input` over the table (its unit), or None without
    /// such a column (linear interpolation never leaves the samples' range).
    pub fn range(&self, input: Input) -> Option<[f64; 2]> {
        self.0.range(input)
    }

    /// Writes the values at t = 0 onto the configuration (`load.input_speed_rpm`,
    /// `load.output_torque_n_m`), so that the static start matches the first inputs.
    pub fn apply_initial(&self, c: &mut Config) {
        if let Some(w) = self.value(Input::Speed, 0.0) {
            c.load.input_speed_rpm = w * 30.0 / std::f64::consts::PI;
        }
        if let Some(t) = self.value(Input::LoadTorque, 0.0) {
            c.load.output_torque_n_m = t;
        }
    }

    fn apply(&self, sim: &mut Simulation, drive: Drive, t: f64) {
        match drive {
            Drive::Speed => {
                if let Some(w) = self.value(Input::Speed, t) {
                    sim.set_input_speed(w);
                }
            }
            Drive::Torque => {
                if let Some(m) = self.value(Input::Torque, t) {
                    sim.set_input_torque(m);
                }
            }
        }
        if let Some(m) = self.value(Input::LoadTorque, t) {
            sim.set_load_torque(m);
        }
    }
}

/// A parameter change during a scheduled run (`--set-at TIME:KEY=VALUE`): from the first
/// communication point at or after `time_s` on, `KEY=VALUE` holds, as when a co-simulation
/// master sets a tunable FMU parameter there before the step. Only the parameters whose change
/// between steps is physical ([`Tunables::keys`], by configuration key or FMU name).
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterChange {
    /// Time of the change (s, >= 0).
    pub time_s: f64,
    /// The assignment `key=value`, as for `--set`.
    pub set: String,
}

impl ParameterChange {
    /// Parses `TIME:KEY=VALUE` (TIME in s). The error names the argument and the rule.
    pub fn parse(arg: &str) -> Result<ParameterChange> {
        let bad = |rule: String| Error::invalid("--set-at", arg, rule);
        let (time, set) = arg
            .split_once(':')
            .ok_or_else(|| bad("must be TIME:KEY=VALUE (TIME in s)".into()))?;
        let time_s: f64 = time
            .trim()
            .parse()
            .map_err(|_| bad(format!("time {time:?} must be a number (s)")))?;
        if !(time_s.is_finite() && time_s >= 0.0) {
            return Err(bad(format!("time {time_s} must be finite and >= 0 s")));
        }
        let (key, _) = set
            .split_once('=')
            .ok_or_else(|| bad("must be TIME:KEY=VALUE (TIME in s)".into()))?;
        let key = key.trim();
        let config_key = crate::config::names::config_key_of(key).unwrap_or(key);
        if !Tunables::is_tunable_key_form(config_key) {
            return Err(bad(format!(
                "{key} cannot change during a run (the parameters that can: {})",
                Tunables::key_forms().join(", ")
            )));
        }
        Ok(ParameterChange {
            time_s,
            set: set.trim().to_string(),
        })
    }
}

/// The tunable values from each change on: the changes in time order (stable), each applied
/// on top of the ones before. Errors name the `--set-at` argument and the rule.
/// A system file's bearings carry their own ball-pass law, which no tunable key reaches (the
/// shared amplitude `bearing.fluctuation_n_per_m` is the paper layout's): the tunable values
/// `cfg` describes keep `as_built`'s amplitude there (the FMU keeps it the same way).
fn change_points(
    cfg: &Config,
    as_built: f64,
    changes: &[ParameterChange],
) -> Result<Vec<(f64, Tunables)>> {
    let mut sorted: Vec<&ParameterChange> = changes.iter().collect();
    sorted.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    let mut now = cfg.clone();
    let mut out = Vec::with_capacity(sorted.len());
    for c in sorted {
        let arg = format!("{}:{}", c.time_s, c.set);
        now = now
            .with_overrides(&[c.set.as_str()])
            .map_err(|e| Error::invalid("--set-at", &arg, e.to_string()))?;
        let mut t = Tunables::from_config(&now)
            .map_err(|e| Error::invalid("--set-at", &arg, e.to_string()))?;
        if now.has_items() {
            t.bearing_fluctuation_n_per_m = as_built;
        }
        out.push((c.time_s, t));
    }
    Ok(out)
}

/// Runs `gb` from 0 to `duration_s` in communication steps of `hold_s`, the inputs of
/// `schedule` sampled at each step's start and held over it; records the outputs at t = 0 and
/// after every step (times written as k hold_s), statistics over the whole run.
/// `progress(fraction)` is called about a hundred times.
pub fn run_scheduled(
    gb: &Gearbox,
    schedule: &InputSchedule,
    hold_s: f64,
    duration_s: f64,
    progress: Option<&dyn Fn(f64)>,
) -> Result<RunResult> {
    run_scheduled_with(gb, schedule, &[], hold_s, duration_s, progress)
}

/// [`run_scheduled`] with parameter changes: each applies at the first communication point
/// t_k = k hold_s at or after its time (within 1e-9 relative), before the step from t_k, as a
/// master's fmi2SetReal of a tunable parameter before fmi2DoStep. All changes are checked
/// before the run starts.
pub fn run_scheduled_with(
    gb: &Gearbox,
    schedule: &InputSchedule,
    changes: &[ParameterChange],
    hold_s: f64,
    duration_s: f64,
    progress: Option<&dyn Fn(f64)>,
) -> Result<RunResult> {
    if !(hold_s.is_finite() && hold_s > 0.0) {
        return Err(Error::invalid(
            "--hold",
            hold_s,
            "must be finite and > 0 (s)",
        ));
    }
    if !(duration_s.is_finite() && duration_s > 0.0) {
        return Err(Error::invalid(
            "--duration",
            duration_s,
            "must be finite and > 0 (s)",
        ));
    }
    let steps = (duration_s / hold_s).round() as u64;
    if steps == 0 || ((steps as f64) * hold_s - duration_s).abs() > 1e-9 * duration_s {
        return Err(Error::invalid(
            "--hold",
            hold_s,
            format!("must divide the duration {duration_s} s into whole steps"),
        ));
    }
    let drive = gb.config.simulation.drive;
    for c in changes {
        let key = c
            .set
            .split_once('=')
            .map_or(c.set.as_str(), |(k, _)| k)
            .trim();
        let config_key = crate::config::names::config_key_of(key).unwrap_or(key);
        if !Tunables::is_tunable_key(&gb.train, config_key) {
            return Err(Error::invalid(
                "--set-at",
                format!("{}:{}", c.time_s, c.set),
                format!(
                    "{key} cannot change during a run of this train (the parameters that can: {})",
                    Tunables::keys(&gb.train).join(", ")
                ),
            ));
        }
    }
    let mut sim = Simulation::new(gb)?;
    let points = change_points(
        &gb.config,
        sim.tunables().bearing_fluctuation_n_per_m,
        changes,
    )?;
    for (t, p) in &points {
        sim.check_tunables(p)
            .map_err(|e| Error::invalid("--set-at", t, e.to_string()))?;
    }
    let mut next = 0;
    let mut h = Histories::with_capacity(gb, steps as usize + 1);
    schedule.apply(&mut sim, drive, 0.0);
    h.push(sim.outputs());
    let tick = (steps / 100).max(1);
    for k in 0..steps {
        let t = k as f64 * hold_s;
        let eps = 1e-9 * t.abs().max(hold_s);
        while next < points.len() && points[next].0 <= t + eps {
            sim.set_tunables(&points[next].1)?;
            next += 1;
        }
        schedule.apply(&mut sim, drive, t);
        sim.advance(hold_s)?;
        h.push(sim.outputs());
        *h.time_s.last_mut().expect("pushed") = (k + 1) as f64 * hold_s;
        if let Some(p) = progress {
            if (k + 1) % tick == 0 {
                p((k + 1) as f64 / steps as f64);
            }
        }
    }
    h.time_s[0] = 0.0;
    summarise(gb, &sim, h, duration_s, 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const CSV: &str = "\"time\",\"input.speed\",\"output.loadTorque\"\n0,50,100\n0.3,50,100\n0.5,60,150\n0.7,60,150\n0.7,60,120\n1,60,120\n";

    #[test]
    fn interpolates_holds_and_takes_the_value_after_an_event() {
        let s = InputSchedule::parse(CSV, "in.csv").unwrap();
        assert_eq!(s.inputs(), vec![Input::Speed, Input::LoadTorque]);
        assert_eq!(s.value(Input::LoadTorque, -1.0), Some(100.0));
        assert!((s.value(Input::LoadTorque, 0.4).unwrap() - 125.0).abs() < 1e-12);
        assert_eq!(s.value(Input::LoadTorque, 0.7), Some(120.0));
        assert_eq!(s.value(Input::LoadTorque, 700.0 * 1e-3), Some(120.0));
        assert_eq!(s.value(Input::LoadTorque, 0.69), Some(150.0));
        assert_eq!(s.value(Input::LoadTorque, 2.0), Some(120.0));
        assert!((s.value(Input::Speed, 0.4).unwrap() - 55.0).abs() < 1e-12);
        assert_eq!(s.value(Input::Torque, 0.4), None);
    }

    #[test]
    fn bad_tables_name_the_column_line_and_rule() {
        let e = InputSchedule::parse("time,speed\n0,1\n", "in.csv").unwrap_err();
        assert!(e.to_string().contains("speed"), "{e}");
        assert!(e.to_string().contains("must be one of"), "{e}");
        let e = InputSchedule::parse("time,input.speed\n0,1\n1,x\n", "in.csv").unwrap_err();
        assert!(e.to_string().contains("line 3"), "{e}");
        let e = InputSchedule::parse("time,input.speed\n1,1\n0,1\n", "in.csv").unwrap_err();
        assert!(e.to_string().contains("must not be before"), "{e}");
        let e = InputSchedule::parse("t,input.speed\n0,1\n", "in.csv").unwrap_err();
        assert!(e.to_string().contains("first column"), "{e}");
    }
}
