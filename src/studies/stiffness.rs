//! Shaft stiffness study (seed Section 7.2-7.3, Table 7): the shaft stiffness scaled by
//! 0.25 ... 10 (`shaft.stiffness_factor`) on any train: natural frequencies, mode kinds (the
//! orders of Table 7 beside the paper's for the paper's layout), each shaft's static
//! deflection maximum by name, the load difference between the first and the last bearing of
//! each shaft with two or more, and the resonance speeds of a (coarser) sweep.

use super::sweep::{self, AttributedPeak, SweepOptions, SweepResult};
use crate::config::Config;
use crate::error::Result;
use crate::gearbox::Gearbox;
use crate::paper;
use crate::plot::Chart;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

/// The paper's stiffness factors.
pub const FACTORS: [f64; 6] = [0.25, 0.5, 1.0, 2.0, 4.0, 10.0];

/// One stiffness factor.
#[derive(Debug, Clone, Serialize)]
pub struct StiffnessCase {
    /// Shaft stiffness factor (-).
    pub factor: f64,
    /// First twenty natural frequencies (Hz).
    pub frequencies_hz: Vec<f64>,
    /// Their kinds, RV / LV / TV.
    pub kinds: Vec<String>,
    /// Maximum static deflection per shaft (m) and global node.
    pub max_deflection: Vec<(String, f64, usize)>,
    /// The shafts with two or more bearings, whose end loads follow (names).
    pub bearing_shafts: Vec<String>,
    /// Radial loads of the first and the last bearing along each of those shafts (N).
    pub bearing_radial_n: Vec<[f64; 2]>,
    /// |difference| of the two end loads of each shaft (N).
    pub bearing_difference_n: Vec<f64>,
    /// Resonance speeds of the sweep (None without sweep).
    pub resonances: Option<Vec<AttributedPeak>>,
    /// The sweep itself.
    #[serde(skip)]
    pub sweep: Option<SweepResult>,
}

/// The study.
#[derive(Debug, Clone, Serialize)]
pub struct StiffnessStudy {
    /// Configuration summary of the base model.
    pub configuration: String,
    /// Cases in factor order.
    pub cases: Vec<StiffnessCase>,
    /// The paper's layout: Table 7 and the paper's first frequencies beside the model's.
    pub paper: bool,
}

/// Runs the study on `base` for `factors`; with `sweep_opt` each case is swept.
pub fn study(
    base: &Config,
    factors: &[f64],
    sweep_opt: Option<&SweepOptions>,
    progress: Option<&(dyn Fn(usize, usize) + Sync)>,
) -> Result<StiffnessStudy> {
    study_reusing(base, factors, sweep_opt, progress, None)
}

/// [`study`], taking the sweep of one factor from `reuse` = (factor, sweep) instead of
/// running it (the paper report's finer nominal sweep).
pub fn study_reusing(
    base: &Config,
    factors: &[f64],
    sweep_opt: Option<&SweepOptions>,
    progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    reuse: Option<(f64, &SweepResult)>,
) -> Result<StiffnessStudy> {
    let paper = Gearbox::new(base)?.is_paper_layout();
    let mut cases = Vec::new();
    for &f in factors {
        let mut c = base.clone();
        c.shaft.stiffness_factor = f;
        let gb = Gearbox::new(&c)?;
        let m = gb.modes()?;
        let st = gb.statics()?;
        // per shaft with two or more bearings: the first and the last along it
        let mut radial = Vec::new();
        let mut bearing_shafts = Vec::new();
        for (s, sh) in gb.system.shafts.iter().enumerate() {
            let mut on: Vec<(f64, f64)> = gb
                .system
                .bearings
                .iter()
                .zip(&st.bearings)
                .filter(|(b, _)| b.at.shaft == s)
                .map(|(b, r)| (gb.system.axial_position_m(b.at), r.radial_n))
                .collect();
            if on.len() < 2 {
                continue;
            }
            on.sort_by(|a, b| a.0.total_cmp(&b.0));
            radial.push([on[0].1, on[on.len() - 1].1]);
            bearing_shafts.push(sh.name.clone());
        }
        let sw = match (sweep_opt, reuse) {
            (_, Some((rf, r))) if rf == f => Some(r.clone()),
            (Some(o), _) => Some(sweep::sweep(&c, o, progress)?),
            (None, _) => None,
        };
        cases.push(StiffnessCase {
            factor: f,
            frequencies_hz: m.modes.iter().take(20).map(|x| x.frequency_hz).collect(),
            kinds: m
                .modes
                .iter()
                .take(20)
                .map(|x| x.kind.paper_code().to_string())
                .collect(),
            max_deflection: st
                .shafts
                .iter()
                .map(|s| (s.name.clone(), s.max_deflection_m, s.node))
                .collect(),
            bearing_difference_n: radial.iter().map(|r| (r[0] - r[1]).abs()).collect(),
            bearing_shafts,
            bearing_radial_n: radial,
            resonances: sw.as_ref().map(|s| s.resonance_speeds()),
            sweep: sw,
        });
    }
    Ok(StiffnessStudy {
        configuration: super::config_summary(base),
        cases,
        paper,
    })
}

/// Table 7's factor columns, in [`FACTORS`] order, and its orders.
pub const TABLE7_ORDERS: [usize; 6] = [4, 5, 15, 18, 19, 20];

/// The study as tables, Table 7 side by side.
pub fn table(s: &StiffnessStudy) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "# shaft stiffness study; {}\n", s.configuration);
    let _ = write!(o, "{:<6}", "order");
    for c in &s.cases {
        let _ = write!(o, " {:>14}", format!("{}k (Hz)", c.factor));
    }
    let _ = writeln!(o);
    for i in 0..20 {
        let _ = write!(o, "{:<6}", i + 1);
        for c in &s.cases {
            let _ = write!(
                o,
                " {:>10.1} {:<3}",
                c.frequencies_hz.get(i).copied().unwrap_or(f64::NAN),
                c.kinds.get(i).map(|x| x.as_str()).unwrap_or("")
            );
        }
        let _ = writeln!(o);
    }
    if s.paper {
        paper_lines(&mut o, s);
    }
    shaft_lines(&mut o, s);
    o
}

/// The paper's first frequencies and Table 7's kinds beside the model's.
fn paper_lines(o: &mut String, s: &StiffnessStudy) {
    let _ = writeln!(o, "\nfirst frequency: 0.25k {:.2} Hz (paper {}), 0.5k {:.2} Hz (paper {}), increase {:.1}% (paper 41%)",
        first(s, 0.25), paper::FIRST_FREQUENCY_AT_025K_HZ, first(s, 0.5), paper::FIRST_FREQUENCY_AT_05K_HZ,
        100.0 * (first(s, 0.5) / first(s, 0.25) - 1.0));
    let _ = writeln!(o, "\nTable 7 mode kinds, model / paper:");
    let _ = write!(o, "{:<6}", "order");
    for c in &s.cases {
        let _ = write!(o, " {:>9}", format!("{}k", c.factor));
    }
    let _ = writeln!(o);
    for (r, ord) in TABLE7_ORDERS.iter().enumerate() {
        let _ = write!(o, "{:<6}", ord);
        for c in &s.cases {
            let p = FACTORS
                .iter()
                .position(|f| *f == c.factor)
                .map(|j| paper::TABLE7_KINDS[r][j])
                .unwrap_or("?");
            let _ = write!(
                o,
                " {:>9}",
                format!(
                    "{}/{}",
                    c.kinds.get(ord - 1).map(|x| x.as_str()).unwrap_or("?"),
                    p
                )
            );
        }
        let _ = writeln!(o);
    }
}

/// Per factor each shaft's largest deflection and its bearings' end-load difference, by name,
/// and the resonance speeds of the sweeps.
fn shaft_lines(o: &mut String, s: &StiffnessStudy) {
    let Some(first) = s.cases.first() else {
        return;
    };
    let _ = write!(o, "\n{:<8}", "factor");
    for (name, _, _) in &first.max_deflection {
        let _ = write!(o, " {:>18}", format!("{name} max (um)"));
    }
    for name in &first.bearing_shafts {
        let _ = write!(o, " {:>18}", format!("{name} dF (N)"));
    }
    let _ = writeln!(o);
    for c in &s.cases {
        let _ = write!(o, "{:<8}", c.factor);
        for (_, d, _) in &c.max_deflection {
            let _ = write!(o, " {:>18.4}", d * 1e6);
        }
        for d in &c.bearing_difference_n {
            let _ = write!(o, " {d:>18.2}");
        }
        let _ = writeln!(o);
    }
    if s.cases.iter().any(|c| c.resonances.is_some()) {
        let _ = writeln!(o, "\nresonance speeds (rpm) of the sweeps:");
        for c in &s.cases {
            if let Some(r) = &c.resonances {
                let _ = writeln!(
                    o,
                    "{:<6} {}",
                    format!("{}k", c.factor),
                    r.iter()
                        .map(|p| format!("{:.0} [{}]", p.peak.rpm, p.label()))
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
        }
    }
}

fn first(s: &StiffnessStudy, f: f64) -> f64 {
    s.cases
        .iter()
        .find(|c| c.factor == f)
        .and_then(|c| c.frequencies_hz.first().copied())
        .unwrap_or(f64::NAN)
}

/// Writes `stiffness_frequencies.svg` (first ten frequencies against the factor),
/// `stiffness_deflection.svg`, and each case's sweep curves into `dir`.
pub fn plots(s: &StiffnessStudy, dir: &Path) -> Result<()> {
    let mut c = Chart::new(
        "natural frequencies against shaft stiffness factor",
        "shaft stiffness factor (-)",
        "frequency (Hz)",
    );
    for i in 0..10 {
        c = c.with(
            &format!("mode {}", i + 1),
            s.cases
                .iter()
                .map(|k| {
                    (
                        k.factor,
                        k.frequencies_hz.get(i).copied().unwrap_or(f64::NAN),
                    )
                })
                .collect(),
        );
    }
    // headroom above the highest curve for the legend
    let top = c
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(|y| y.is_finite())
        .fold(0.0, f64::max);
    c.y_range = Some((0.0, 1.8 * top));
    c.write(&dir.join("stiffness_frequencies.svg"))?;
    let mut d = Chart::new(
        "maximum static deflection against shaft stiffness factor",
        "shaft stiffness factor (-)",
        "deflection (um)",
    );
    for j in 0..s.cases.first().map_or(0, |k| k.max_deflection.len()) {
        let name = s
            .cases
            .first()
            .map(|k| k.max_deflection[j].0.clone())
            .unwrap_or_default();
        d = d.with(
            &name,
            s.cases
                .iter()
                .map(|k| (k.factor, k.max_deflection[j].1 * 1e6))
                .collect(),
        );
    }
    d.write(&dir.join("stiffness_deflection.svg"))?;
    for k in &s.cases {
        if let Some(sw) = &k.sweep {
            sweep::plots(sw, dir, &format!("stiffness_{}k_", k.factor))?;
        }
    }
    Ok(())
}
