//! Input signals of the drive over time, the way an FMI master's input file gives them: a table
//! of speed set-point and shaft speed (rad/s) over time (s), read from CSV, linearly
//! interpolated, the first / last row held outside it, and at a discontinuity (two rows with
//! the same time) the value after it. [`crate::simulate`] samples it at every communication
//! point and holds the value over the step, as FMPy's `simulate_fmu` does with an input file.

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

pub use fmi_cs::input_table::BadInput;
use fmi_cs::input_table::{Columns, InputTable};

/// The columns a drive input table may have.
const COLUMNS: Columns<Signal> = Columns {
    signal: Signal::from_column,
    rule: "must be speed.setpoint or shaft.speed (or setpoint_rad_s, shaft_speed_rad_s)",
    repeated: "names a signal a second time",
};

/// Piecewise-linear input signals over time (rad/s), read by the framework's input-table
/// reader ([`InputTable`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule(InputTable<Signal>);

impl Schedule {
    /// Parses CSV text: a header with `time` (or `time_s`) first, then `speed.setpoint` /
    /// `setpoint_rad_s` and/or `shaft.speed` / `shaft_speed_rad_s` (rad/s); names may be
    /// double-quoted. `source` names the text in errors.
    pub fn parse(text: &str, source: &str) -> Result<Schedule, BadInput> {
        InputTable::parse(text, source, &COLUMNS).map(Schedule)
    }

    /// Reads and parses a CSV file.
    pub fn load(path: &std::path::Path) -> Result<Schedule, BadInput> {
        InputTable::load(path, &COLUMNS).map(Schedule)
    }

    /// Whether the schedule has a column for `signal`.
    pub fn has(&self, signal: Signal) -> bool {
        self.0.has(signal)
    }

    /// Value of `signal` at `t` (s) in rad/s, or None without such a column (see
    /// [`InputTable::value`]).
    pub fn value(&self, signal: Signal, t: f64) -> Option<f64> {
        self.0.value(signal, t)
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
