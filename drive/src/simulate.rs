//! The drive run the way a co-simulation master runs the FMU, without the FMI layer: the motor
//! model of [`crate::motor`] stepped directly, in communication steps of h from StartTime to
//! StopTime, the inputs of a [`Schedule`] sampled at every communication point t_k and held
//! over [t_k, t_k + h) (a signal without a column stays at its start value 0 rad/s). The
//! outputs are recorded at StartTime (after the first inputs are set) and after every step,
//! before the next inputs are set, as FMPy's `simulate_fmu` records them. This is the
//! independent reference of the drive's FMI cross-check package (`drive-simulate`).

use crate::motor::{Drive, Params};
use crate::schedule::{BadInput, Schedule, Signal};

/// The communication grid of a run (s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// StartTime (s).
    pub start_s: f64,
    /// StopTime (s), > StartTime.
    pub stop_s: f64,
    /// Communication step h (s), > 0, dividing StopTime - StartTime into whole steps.
    pub step_s: f64,
}

impl Grid {
    /// Number of communication steps, after checking the rules (errors name the option).
    pub fn steps(&self) -> Result<usize, BadInput> {
        if !self.start_s.is_finite() {
            return Err(BadInput::new("--start", self.start_s, "must be finite (s)"));
        }
        if !(self.stop_s.is_finite() && self.stop_s > self.start_s) {
            return Err(BadInput::new(
                "--stop",
                self.stop_s,
                format!("must be finite and > --start = {} s", self.start_s),
            ));
        }
        if !(self.step_s.is_finite() && self.step_s > 0.0) {
            return Err(BadInput::new(
                "--step",
                self.step_s,
                "must be finite and > 0 (s)",
            ));
        }
        let span = self.stop_s - self.start_s;
        let n = (span / self.step_s).round();
        if n < 1.0 || (n * self.step_s - span).abs() > 1e-9 * span {
            return Err(BadInput::new(
                "--step",
                self.step_s,
                format!("must divide StopTime - StartTime = {span} s into whole steps"),
            ));
        }
        if n > 1e8 {
            return Err(BadInput::new(
                "--step",
                self.step_s,
                format!("gives {n} steps over {span} s: at most 1e8"),
            ));
        }
        Ok(n as usize)
    }
}

/// The columns of a [`Record`] row, with units, in order.
pub const COLUMNS: [&str; 15] = [
    "time_s",
    "setpoint_rad_s",
    "shaft_speed_rad_s",
    "shaft_torque_n_m",
    "air_gap_torque_n_m",
    "current_a",
    "voltage_v",
    "torque_reference_n_m",
    "speed_error_rad_s",
    "torque_limited",
    "voltage_limited",
    "electrical_energy_j",
    "shaft_energy_j",
    "copper_loss_j",
    "viscous_loss_j",
];

/// Recorded rows, one per communication point, values in the order of [`COLUMNS`] (SI units;
/// the two limit flags as 0 / 1).
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub rows: Vec<[f64; COLUMNS.len()]>,
}

fn row(t: f64, d: &Drive) -> [f64; COLUMNS.len()] {
    let o = d.outputs();
    let s = &d.state;
    [
        t,
        d.setpoint_rad_s,
        d.speed_rad_s,
        o.shaft_torque_n_m,
        o.air_gap_torque_n_m,
        o.current_a,
        o.voltage_v,
        o.torque_reference_n_m,
        o.speed_error_rad_s,
        f64::from(u8::from(o.torque_limited)),
        f64::from(u8::from(o.voltage_limited)),
        s.electrical_energy_j,
        s.shaft_energy_j,
        s.copper_loss_j,
        s.viscous_loss_j,
    ]
}

fn hold(d: &mut Drive, schedule: &Schedule, t: f64) {
    if let Some(w) = schedule.value(Signal::Setpoint, t) {
        d.setpoint_rad_s = w;
    }
    if let Some(w) = schedule.value(Signal::ShaftSpeed, t) {
        d.speed_rad_s = w;
    }
}

/// Runs a drive with `params` (starting at rest) over `grid`, driven by `schedule`.
pub fn run(params: Params, schedule: &Schedule, grid: Grid) -> Result<Record, BadInput> {
    let steps = grid.steps()?;
    let mut d = Drive::new(params).map_err(|e| BadInput::new(e.name, e.value, e.rule))?;
    let mut rows = Vec::with_capacity(steps + 1);
    hold(&mut d, schedule, grid.start_s);
    rows.push(row(grid.start_s, &d));
    for k in 0..steps {
        let t = grid.start_s + k as f64 * grid.step_s;
        hold(&mut d, schedule, t);
        d.advance(grid.step_s);
        if !(d.state.current_a.is_finite() && d.state.integral_n_m.is_finite()) {
            return Err(BadInput::new(
                format!("drive state after the step at t = {t} s"),
                d.state.current_a,
                "must stay finite (check the parameters and inputs)",
            ));
        }
        rows.push(row(grid.start_s + (k + 1) as f64 * grid.step_s, &d));
    }
    Ok(Record { rows })
}

impl Record {
    /// CSV text: the [`COLUMNS`] header, then every row with shortest round-trip numbers.
    pub fn to_csv(&self) -> String {
        let mut s = String::with_capacity(32 * COLUMNS.len() * (self.rows.len() + 1));
        s.push_str(&COLUMNS.join(","));
        s.push('\n');
        for r in &self.rows {
            for (j, x) in r.iter().enumerate() {
                if j > 0 {
                    s.push(',');
                }
                s.push_str(&format!("{x:?}"));
            }
            s.push('\n');
        }
        s
    }

    /// The column named `name` of [`COLUMNS`].
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = COLUMNS.iter().position(|c| *c == name)?;
        Some(self.rows.iter().map(|r| r[j]).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(step_s: f64) -> Grid {
        Grid {
            start_s: 0.0,
            stop_s: 0.1,
            step_s,
        }
    }

    #[test]
    fn inputs_are_held_per_step_as_a_master_does() {
        // set-point step inside the 4th step: sampled from the 5th communication point on
        let s = Schedule::parse(
            "time,speed.setpoint,shaft.speed\n0,0,0\n0.0345,0,0\n0.0345,50,0\n0.1,50,10\n",
            "in",
        )
        .unwrap();
        let r = run(Params::default(), &s, grid(0.01)).unwrap();
        assert_eq!(r.rows.len(), 11);
        let t = r.column("time_s").unwrap();
        let sp = r.column("setpoint_rad_s").unwrap();
        let err = r.column("speed_error_rad_s").unwrap();
        // the set-point recorded at t_k is the one held over the step ending at t_k
        assert_eq!(&sp[..5], &[0.0; 5]);
        assert_eq!(sp[5], 50.0);
        assert!((t[10] - 0.1).abs() < 1e-15);
        // the same as stepping the motor by hand
        let mut d = Drive::new(Params::default()).unwrap();
        for k in 0..10 {
            let tk = k as f64 * 0.01;
            d.setpoint_rad_s = if tk >= 0.0345 { 50.0 } else { 0.0 };
            d.speed_rad_s = s.value(Signal::ShaftSpeed, tk).unwrap();
            d.advance(0.01);
            assert_eq!(r.rows[k + 1][5], d.state.current_a, "step {k}");
            assert_eq!(err[k + 1], d.setpoint_rad_s - d.speed_rad_s);
        }
    }

    #[test]
    fn a_missing_signal_stays_at_zero() {
        let s = Schedule::parse("time,speed.setpoint\n0,10\n", "in").unwrap();
        let r = run(Params::default(), &s, grid(0.01)).unwrap();
        assert!(r
            .column("shaft_speed_rad_s")
            .unwrap()
            .iter()
            .all(|&w| w == 0.0));
        assert!(r.column("current_a").unwrap()[10] > 0.0);
    }

    #[test]
    fn bad_grids_name_the_option_value_and_rule() {
        let s = Schedule::parse("time,speed.setpoint\n0,10\n", "in").unwrap();
        let e = run(Params::default(), &s, grid(0.03)).unwrap_err();
        assert_eq!(e.what, "--step");
        assert!(e.rule.contains("whole steps"), "{e}");
        let e = run(Params::default(), &s, grid(-1.0)).unwrap_err();
        assert_eq!(e.to_string(), "--step = -1: must be finite and > 0 (s)");
        let g = Grid {
            start_s: 1.0,
            stop_s: 0.5,
            step_s: 0.1,
        };
        assert_eq!(run(Params::default(), &s, g).unwrap_err().what, "--stop");
        let p = Params {
            resistance_ohm: 0.0,
            ..Params::default()
        };
        let e = run(p, &s, grid(0.01)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "motor.resistance = 0: must be finite and > 0"
        );
    }

    #[test]
    fn csv_has_units_in_the_header_and_round_trips() {
        let s = Schedule::parse("time,speed.setpoint\n0,10\n", "in").unwrap();
        let r = run(Params::default(), &s, grid(0.05)).unwrap();
        let text = r.to_csv();
        let mut lines = text.lines();
        assert_eq!(lines.next().unwrap(), COLUMNS.join(","));
        let last: Vec<f64> = lines
            .last()
            .unwrap()
            .split(',')
            .map(|c| c.parse().unwrap())
            .collect();
        assert_eq!(last.as_slice(), r.rows[2].as_slice());
    }
}
