//! `drive-simulate`: the drive run without the FMI layer, for the cross-check package's
//! reference. Reads an input CSV (`time` in s, then `speed.setpoint` and/or `shaft.speed` in
//! rad/s, as an FMI master's input file), steps the motor model of `dc_motor_drive::motor`
//! directly with every parameter at its default (the FMU's start values) and the inputs sampled
//! at every communication point and held over the step, and writes one row per communication
//! point (columns with units, see `dc_motor_drive::simulate::COLUMNS`).
//!
//! ```text
//! drive-simulate --inputs IN.csv --stop S [--start S] [--step S] [--csv OUT.csv]
//! ```
//! `--start` defaults to 0 s, `--step` to 1e-3 s; without `--csv` the table goes to stdout.

use std::path::PathBuf;
use std::process::ExitCode;

use dc_motor_drive::motor::Params;
use dc_motor_drive::schedule::{BadInput, Schedule};
use dc_motor_drive::simulate::{run, Grid};

const USAGE: &str =
    "usage: drive-simulate --inputs IN.csv --stop S [--start S] [--step S] [--csv OUT.csv]";

fn seconds(option: &str, text: &str) -> Result<f64, BadInput> {
    text.parse()
        .map_err(|_| BadInput::new(option, text, "must be a number (s)"))
}

fn main_result() -> Result<(), String> {
    let mut inputs: Option<PathBuf> = None;
    let mut csv: Option<PathBuf> = None;
    let (mut start_s, mut stop_s, mut step_s) = (0.0, None, 1e-3);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let value = args
            .next()
            .ok_or_else(|| format!("{a}: needs a value\n{USAGE}"))?;
        match a.as_str() {
            "--inputs" => inputs = Some(PathBuf::from(value)),
            "--csv" => csv = Some(PathBuf::from(value)),
            "--start" => start_s = seconds("--start", &value).map_err(|e| e.to_string())?,
            "--stop" => stop_s = Some(seconds("--stop", &value).map_err(|e| e.to_string())?),
            "--step" => step_s = seconds("--step", &value).map_err(|e| e.to_string())?,
            _ => return Err(format!("unknown option {a}\n{USAGE}")),
        }
    }
    let inputs = inputs.ok_or_else(|| format!("--inputs is required\n{USAGE}"))?;
    let stop_s = stop_s.ok_or_else(|| format!("--stop is required\n{USAGE}"))?;
    let schedule = Schedule::load(&inputs).map_err(|e| e.to_string())?;
    let grid = Grid {
        start_s,
        stop_s,
        step_s,
    };
    let record = run(Params::default(), &schedule, grid).map_err(|e| e.to_string())?;
    let text = record.to_csv();
    match csv {
        Some(p) => std::fs::write(&p, text).map_err(|e| format!("--csv {}: {e}", p.display())),
        None => {
            print!("{text}");
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    match main_result() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("drive-simulate: {e}");
            ExitCode::from(2)
        }
    }
}
