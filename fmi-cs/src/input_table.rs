//! Input signals over time the way a co-simulation master's input file gives them: a CSV table
//! with time (s) first and one column per FMU input, linearly interpolated, the first / last
//! row held outside it, and at a discontinuity (two rows with the same time) the value after
//! it. One reader for every model of the workspace: each model says which column names mean
//! which of its inputs ([`Columns`]).

use std::fmt;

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

/// What a model accepts as columns of its input table.
pub struct Columns<S> {
    /// The signal a column header names (the FMU variable or a unit-suffixed name), if any.
    pub signal: fn(&str) -> Option<S>,
    /// The rule for an unknown column, e.g. `"must be shaft.speed (or shaft_speed_rad_s)"`.
    pub rule: &'static str,
    /// The rule for a column that names a signal a second time.
    pub repeated: &'static str,
}

/// Piecewise-linear input signals over time; `S` names the model's inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct InputTable<S> {
    /// Sample times (s), non-decreasing; a repeated time is a discontinuity.
    time_s: Vec<f64>,
    /// The signals and their samples (in each signal's unit).
    columns: Vec<(S, Vec<f64>)>,
}

impl<S: Copy + PartialEq> InputTable<S> {
    /// Parses CSV text: a header with `time` (or `time_s`) first, then the columns `columns`
    /// accepts; names may be double-quoted; blank lines are skipped. `source` names the text in
    /// errors.
    pub fn parse(text: &str, source: &str, columns: &Columns<S>) -> Result<Self, BadInput> {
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
        let mut cols: Vec<(S, Vec<f64>)> = Vec::new();
        for n in &names[1..] {
            let s = (columns.signal)(n)
                .ok_or_else(|| BadInput::new(format!("{source}: column"), n, columns.rule))?;
            if cols.iter().any(|(c, _)| *c == s) {
                return Err(BadInput::new(
                    format!("{source}: column"),
                    n,
                    columns.repeated,
                ));
            }
            cols.push((s, Vec::new()));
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
                let at = || format!("{source}: line {}, {name}", no + 1);
                let v: f64 = c
                    .parse()
                    .map_err(|_| BadInput::new(at(), c, "must be a number"))?;
                if !v.is_finite() {
                    return Err(BadInput::new(at(), c, "must be finite"));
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
            for (j, (_, col)) in cols.iter_mut().enumerate() {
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
        Ok(InputTable {
            time_s,
            columns: cols,
        })
    }

    /// Reads and parses a CSV file (errors name the option `--inputs`).
    pub fn load(path: &std::path::Path, columns: &Columns<S>) -> Result<Self, BadInput> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| BadInput::new("--inputs", path.display(), format!("unreadable: {e}")))?;
        Self::parse(&text, &path.display().to_string(), columns)
    }

    /// The signals of the table, in column order.
    pub fn signals(&self) -> Vec<S> {
        self.columns.iter().map(|(s, _)| *s).collect()
    }

    /// Whether the table has a column for `signal`.
    pub fn has(&self, signal: S) -> bool {
        self.columns.iter().any(|(c, _)| *c == signal)
    }

    /// Value of `signal` at `t` (s), or None without such a column: linear between rows, the
    /// first / last value held outside, the value after a discontinuity at t (times within
    /// 1e-9 relative count as equal).
    pub fn value(&self, signal: S, t: f64) -> Option<f64> {
        let (_, y) = self.columns.iter().find(|(c, _)| *c == signal)?;
        let ts = &self.time_s;
        let eps = 1e-9 * t.abs().max(1e-9);
        // Rows at or before t: the last of them is the value after any event at t.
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

    /// Smallest and largest sample of `signal` (linear interpolation never leaves this
    /// range), or None without such a column.
    pub fn range(&self, signal: S) -> Option<[f64; 2]> {
        let (_, y) = self.columns.iter().find(|(c, _)| *c == signal)?;
        Some(
            y.iter()
                .fold([f64::MAX, f64::MIN], |[a, b], v| [a.min(*v), b.max(*v)]),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Sig {
        A,
        B,
    }

    const COLUMNS: Columns<Sig> = Columns {
        signal: |n| match n {
            "a" | "a_m" => Some(Sig::A),
            "b" => Some(Sig::B),
            _ => None,
        },
        rule: "must be a or b",
        repeated: "names a signal a second time",
    };

    const CSV: &str =
        "\"time\",\"a\",\"b\"\n0.0,0.0,0.0\n0.5,0.0,10.0\n0.5,50.0,10.0\n1.0,50.0,30.0\n";

    #[test]
    fn interpolates_holds_outside_and_takes_the_value_after_a_step() {
        let s = InputTable::parse(CSV, "in.csv", &COLUMNS).unwrap();
        let w = |sig, t| s.value(sig, t).unwrap();
        assert_eq!(w(Sig::B, 0.25), 5.0);
        assert_eq!(w(Sig::B, 0.75), 20.0);
        assert_eq!(w(Sig::A, 0.4999), 0.0);
        assert_eq!(w(Sig::A, 0.5), 50.0);
        assert_eq!(w(Sig::B, -1.0), 0.0);
        assert_eq!(w(Sig::B, 2.0), 30.0);
        assert_eq!(s.range(Sig::B), Some([0.0, 30.0]));
        assert_eq!(s.signals(), vec![Sig::A, Sig::B]);
    }

    #[test]
    fn bad_input_names_the_place_the_value_and_the_rule() {
        let e = |text: &str| InputTable::parse(text, "in.csv", &COLUMNS).unwrap_err();
        assert_eq!(
            e("t,a\n0,1\n").to_string(),
            "in.csv: first column = t: must be time (s), named \"time\" or \"time_s\""
        );
        assert_eq!(
            e("time,c\n0,1\n").to_string(),
            "in.csv: column = c: must be a or b"
        );
        assert_eq!(
            e("time,a\n0,1\n1,x\n").to_string(),
            "in.csv: line 3, a = x: must be a number"
        );
        assert!(e("time,a\n1,1\n0,1\n")
            .to_string()
            .contains("line 3, time = 0: must not be before"));
        assert!(e("time,a\n0,inf\n").to_string().ends_with("must be finite"));
        assert!(e("time,a\n")
            .to_string()
            .ends_with("must have at least one row"));
        assert!(e("time,a,a_m\n0,1,1\n")
            .to_string()
            .ends_with("names a signal a second time"));
        assert!(e("time,a\n0,1,2\n")
            .to_string()
            .ends_with("must have 2 values like the header"));
    }
}
