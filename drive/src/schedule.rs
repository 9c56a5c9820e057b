//! Input signals of the drive over time, the way an FMI master's input file gives them: a table
//! of speed set-point and shaft speed (rad/s) over time (s), read from CSV, linearly
//! interpolated, the first / last row held outside it, and at a discontinuity (two rows with
//! the same time) the value after it. [`crate::simulate`] samples it at every communication
//! point and holds the value over the step, as FMPy's `simulate_fmu` does with an input file.

use std::fmt;

/// One input of the drive a schedule can drive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// Speed set-point (rad/s): FMU input `speed.setpoint`.
    Setpoint,
    /// Shaft speed (rad/s): FMU input `shaft.speed`.
    ShaftSpeed,
}

impl Signal {
    /// The signal a CSV column names: the FMU variable or the unit-suffixed name.
    pub fn from_column(name: &str) -> Option<Signal> {
        match name {
            "speed.setpoint" | "setpoint_rad_s" => Some(Signal::Setpoint),
            "shaft.speed" | "shaft_speed_rad_s" => Some(Signal::ShaftSpeed),
            _ => None,
        }
    }
}

/// Bad input: what (parameter, file position), the value, the rule it breaks.
#[derive(Clone, Debug, PartialEq)]
pub struct BadInput {
    pub what: String,
    pub value: String,
    pub rule: String,
}

impl BadInput {
    pub fn new(what: impl Into<String>, value: impl fmt::Display, rule: impl Into<String>) -> Self {
        BadInput {
            what: what.into(),
            value: value.to_string(),
            rule: rule.into(),
        }
    }
}

impl fmt::Display for BadInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}: {}", self.what, self.value, self.rule)
    }
}

impl std::error::Error for BadInput {}

/// Piecewise-linear input signals over time.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    /// Sample times (s), non-decreasing; a repeated time is a discontinuity.
    time_s: Vec<f64>,
    /// The scheduled signals and their samples (rad/s).
    columns: Vec<(Signal, Vec<f64>)>,
}

impl Schedule {
    /// Parses CSV text: a header with `time` (or `time_s`) first, then `speed.setpoint` /
    /// `setpoint_rad_s` and/or `shaft.speed` / `shaft_speed_rad_s` (rad/s); names may be
    /// double-quoted. `source` names the text in errors.
    pub fn parse(text: &str, source: &str) -> Result<Schedule, BadInput> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines
            .next()
            .ok_or_else(|| BadInput::new(source, "(empty)", "must have a header line"))?;
        let names: Vec<&str> = header
            .split(',')
            .map(|s| s.trim().trim_matches('"'))
            .collect();
        if !matches!(names[0], "time" | "time_s") {
            return Err(BadInput::new(
                format!("{source}: first column"),
                names[0],
                "must be time (s), named \"time\" or \"time_s\"",
            ));
        }
        let mut columns: Vec<(Signal, Vec<f64>)> = Vec::new();
        for n in &names[1..] {
            let s = Signal::from_column(n).ok_or_else(|| {
                BadInput::new(
                    format!("{source}: column"),
                    n,
                    "must be speed.setpoint or shaft.speed (or setpoint_rad_s, shaft_speed_rad_s)",
                )
            })?;
            if columns.iter().any(|(c, _)| *c == s) {
                return Err(BadInput::new(
                    format!("{source}: column"),
                    n,
                    "names a signal a second time",
                ));
            }
            columns.push((s, Vec::new()));
        }
        let mut time_s: Vec<f64> = Vec::new();
        for (no, line) in lines {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != names.len() {
                return Err(BadInput::new(
                    format!("{source}: line {}", no + 1),
                    line,
                    format!("must have {} values like the header", names.len()),
                ));
            }
            let mut row = Vec::with_capacity(cells.len());
            for (c, name) in cells.iter().zip(&names) {
                let v: f64 = c.parse().map_err(|_| {
                    BadInput::new(
                        format!("{source}: line {}, {name}", no + 1),
                        c,
                        "must be a number",
                    )
                })?;
                if !v.is_finite() {
                    return Err(BadInput::new(
                        format!("{source}: line {}, {name}", no + 1),
                        c,
                        "must be finite",
                    ));
                }
                row.push(v);
            }
            if let Some(&last) = time_s.last() {
                if row[0] < last {
                    return Err(BadInput::new(
                        format!("{source}: line {}, time", no + 1),
                        row[0],
                        format!("must not be before the previous row's {last} s"),
                    ));
                }
            }
            time_s.push(row[0]);
            for (j, (_, col)) in columns.iter_mut().enumerate() {
                col.push(row[j + 1]);
            }
        }
        if time_s.is_empty() {
            return Err(BadInput::new(
                source,
                "(no rows)",
                "must have at least one row",
            ));
        }
        Ok(Schedule { time_s, columns })
    }

    /// Reads and parses a CSV file.
    pub fn load(path: &std::path::Path) -> Result<Schedule, BadInput> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| BadInput::new("--inputs", path.display(), format!("unreadable: {e}")))?;
        Schedule::parse(&text, &path.display().to_string())
    }

    /// Whether the schedule has a column for `signal`.
    pub fn has(&self, signal: Signal) -> bool {
        self.columns.iter().any(|(c, _)| *c == signal)
    }

    /// Value of `signal` at `t` (s) in rad/s, or None without such a column: linear between
    /// rows, the first / last value held outside, the value after a discontinuity at t (times
    /// within 1e-9 relative count as equal).
    pub fn value(&self, signal: Signal, t: f64) -> Option<f64> {
        let (_, y) = self.columns.iter().find(|(c, _)| *c == signal)?;
        let ts = &self.time_s;
        let eps = 1e-9 * t.abs().max(1e-9);
        // rows at or before t: the last of them is the value after any event at t
        let n = ts.partition_point(|&x| x <= t + eps);
        Some(if n == 0 {
            y[0]
        } else if n == ts.len() {
            y[n - 1]
        } else {
            let (t0, t1) = (ts[n - 1], ts[n]);
            y[n - 1] + (y[n] - y[n - 1]) * (t - t0) / (t1 - t0)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CSV: &str = "\"time\",\"speed.setpoint\",\"shaft.speed\"\n\
                       0.0,0.0,0.0\n0.5,0.0,10.0\n0.5,50.0,10.0\n1.0,50.0,30.0\n";

    #[test]
    fn interpolates_holds_outside_and_takes_the_value_after_a_step() {
        let s = Schedule::parse(CSV, "in.csv").unwrap();
        let w = |sig, t| s.value(sig, t).unwrap();
        assert_eq!(w(Signal::ShaftSpeed, 0.25), 5.0);
        assert_eq!(w(Signal::ShaftSpeed, 0.75), 20.0);
        assert_eq!(w(Signal::Setpoint, 0.4999), 0.0);
        assert_eq!(w(Signal::Setpoint, 0.5), 50.0);
        assert_eq!(w(Signal::ShaftSpeed, -1.0), 0.0);
        assert_eq!(w(Signal::ShaftSpeed, 2.0), 30.0);
    }

    #[test]
    fn unit_suffixed_names_and_a_missing_column() {
        let s = Schedule::parse("time_s,shaft_speed_rad_s\n0,1\n1,3\n", "x").unwrap();
        assert!(s.has(Signal::ShaftSpeed) && !s.has(Signal::Setpoint));
        assert_eq!(s.value(Signal::ShaftSpeed, 0.5), Some(2.0));
        assert_eq!(s.value(Signal::Setpoint, 0.5), None);
    }

    #[test]
    fn bad_input_names_the_place_the_value_and_the_rule() {
        let e = Schedule::parse("t,shaft.speed\n0,1\n", "in.csv").unwrap_err();
        assert_eq!(
            e.to_string(),
            "in.csv: first column = t: must be time (s), named \"time\" or \"time_s\""
        );
        let e = Schedule::parse("time,motor.current\n0,1\n", "in.csv").unwrap_err();
        assert!(e.to_string().contains("column = motor.current"), "{e}");
        let e = Schedule::parse("time,shaft.speed\n0,1\n1,x\n", "in.csv").unwrap_err();
        assert_eq!(
            e.to_string(),
            "in.csv: line 3, shaft.speed = x: must be a number"
        );
        let e = Schedule::parse("time,shaft.speed\n1,1\n0,1\n", "in.csv").unwrap_err();
        assert!(
            e.to_string()
                .contains("line 3, time = 0: must not be before"),
            "{e}"
        );
        let e = Schedule::parse("time,shaft.speed\n0,inf\n", "in.csv").unwrap_err();
        assert!(e.to_string().ends_with("must be finite"), "{e}");
        let e = Schedule::parse("time,shaft.speed\n", "in.csv").unwrap_err();
        assert!(e.to_string().ends_with("must have at least one row"), "{e}");
        let e =
            Schedule::parse("time,shaft.speed,shaft_speed_rad_s\n0,1,1\n", "in.csv").unwrap_err();
        assert!(
            e.to_string().ends_with("names a signal a second time"),
            "{e}"
        );
    }
}
