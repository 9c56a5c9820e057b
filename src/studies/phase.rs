//! Two-stage phase angle study (seed Section 8.1, Table 8): beta over its allowed range
//! 54..306 deg (13 angles, 21 deg apart, plus the paper's 57 and 277 deg): the intermediate
//! shaft's maximum static deflection, and per stage the dynamic mesh force.
//!
//! Dynamic load fluctuation, two definitions (the paper does not define its "load
//! fluctuation"): per angle (max - min) / mean of the mesh force over the recorded window;
//! and over the angles, (max_beta F_max - min_beta F_max) / mean_beta F_max, the spread of the
//! maximum dynamic load caused by the angle. The paper's "< 7% / < 2%" reads as the second.

use crate::config::Config;
use crate::dynamics::{run, RunOptions};
use crate::error::Result;
use crate::gearbox::Gearbox;
use crate::paper;
use crate::plot::Chart;
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

mod named;
pub use named::study as study_meshes;

/// The 13 angles 54, 75, ..., 306 deg and the paper's 57 and 277 deg, ascending.
pub fn angles() -> Vec<f64> {
    let mut a: Vec<f64> = (0..13).map(|i| 54.0 + 21.0 * i as f64).collect();
    a.extend([57.0, 277.0]);
    a.sort_by(f64::total_cmp);
    a
}

/// One angle.
#[derive(Debug, Clone, Serialize)]
pub struct PhaseCase {
    /// beta (deg).
    pub beta_deg: f64,
    /// Maximum static deflection of the shared shaft (the paper's intermediate shaft) (m).
    pub intermediate_max_deflection_m: f64,
    /// Its node.
    pub node: usize,
    /// Max mesh force per stage (N); None without dynamics.
    pub mesh_max_n: Option<[f64; 2]>,
    /// (max - min) / mean per stage (-).
    pub fluctuation: Option<[f64; 2]>,
}

/// The study.
#[derive(Debug, Clone, Serialize)]
pub struct PhaseStudy {
    /// Configuration summary.
    pub configuration: String,
    /// The two meshes (names): the paper's stage1 and stage2, or those of `--meshes`.
    pub meshes: Vec<String>,
    /// The shaft they share, whose deflection the cases report (the paper's intermediate).
    pub shaft: String,
    /// The shaft turned about it (a system file), None for the paper layout (its output
    /// shaft, by the phase angle key).
    pub moved_shaft: Option<String>,
    /// beta of the file as written (deg), for a system file.
    pub file_beta_deg: Option<f64>,
    /// Cases by angle.
    pub cases: Vec<PhaseCase>,
    /// Angle of the smallest intermediate deflection (deg) and the deflection (m).
    pub min_deflection: (f64, f64),
    /// Angle of the largest (deg) and the deflection (m).
    pub max_deflection: (f64, f64),
    /// Spread of the maximum mesh force over the angles per stage (-).
    pub max_force_spread: Option<[f64; 2]>,
}

/// Runs the study; with `dynamics = Some((transient, record))` a run per angle.
pub fn study(base: &Config, angles: &[f64], dynamics: Option<(f64, f64)>) -> Result<PhaseStudy> {
    let cases: Vec<Result<PhaseCase>> = angles
        .par_iter()
        .map(|&b| {
            let mut c = base.clone();
            c.mesh.phase_angle_deg = b;
            let gb = Gearbox::new(&c)?;
            super::paper_layout_file_only(
                &gb,
                "phase angle",
                "; on a system file: gearbox phase --meshes A,B",
            )?;
            let st = gb.statics()?;
            let (mut mx, mut fl) = (None, None);
            if let Some((tr, rec)) = dynamics {
                let r = run(
                    &gb,
                    &RunOptions {
                        duration_s: tr + rec,
                        discard_s: tr,
                        record_every: 1,
                    },
                    None,
                )?;
                let s = |i: usize| r.stages[i].mesh_force_n;
                mx = Some([s(0).max, s(1).max]);
                fl = Some([
                    (s(0).max - s(0).min) / s(0).mean,
                    (s(1).max - s(1).min) / s(1).mean,
                ]);
            }
            Ok(PhaseCase {
                beta_deg: b,
                intermediate_max_deflection_m: st.shafts[1].max_deflection_m,
                node: st.shafts[1].node,
                mesh_max_n: mx,
                fluctuation: fl,
            })
        })
        .collect();
    let cases: Vec<PhaseCase> = cases.into_iter().collect::<Result<_>>()?;
    Ok(summarise(base, cases))
}

/// The study of `cases` (by angle): the extreme deflections and the spread of the maxima.
fn summarise(base: &Config, cases: Vec<PhaseCase>) -> PhaseStudy {
    let by = |c: &PhaseCase| c.intermediate_max_deflection_m;
    let lo = cases
        .iter()
        .min_by(|a, b| by(a).total_cmp(&by(b)))
        .map(|c| (c.beta_deg, by(c)))
        .unwrap_or((f64::NAN, f64::NAN));
    let hi = cases
        .iter()
        .max_by(|a, b| by(a).total_cmp(&by(b)))
        .map(|c| (c.beta_deg, by(c)))
        .unwrap_or((f64::NAN, f64::NAN));
    let spread = if cases.iter().all(|c| c.mesh_max_n.is_some()) && !cases.is_empty() {
        let f = |i: usize| {
            let v: Vec<f64> = cases.iter().map(|c| c.mesh_max_n.unwrap()[i]).collect();
            let (a, b) = (
                v.iter().cloned().fold(f64::MAX, f64::min),
                v.iter().cloned().fold(f64::MIN, f64::max),
            );
            (b - a) / (v.iter().sum::<f64>() / v.len() as f64)
        };
        Some([f(0), f(1)])
    } else {
        None
    };
    PhaseStudy {
        configuration: super::config_summary(base),
        meshes: vec!["stage1".into(), "stage2".into()],
        shaft: "intermediate".into(),
        moved_shaft: None,
        file_beta_deg: None,
        cases,
        min_deflection: lo,
        max_deflection: hi,
        max_force_spread: spread,
    }
}

/// Tables, Table 8 side by side.
pub fn table(s: &PhaseStudy) -> String {
    let mut o = String::new();
    let paper = s.moved_shaft.is_none();
    let (m1, m2) = (&s.meshes[0], &s.meshes[1]);
    match &s.moved_shaft {
        None => {
            let _ = writeln!(o, "# two-stage phase angle study; {}\n", s.configuration);
        }
        Some(moved) => {
            let _ = writeln!(
                o,
                "# phase angle study of meshes {m1} and {m2} about shaft {}: shaft {moved} turned, beta = a({m2}) - a({m1}) + 90 deg (the file: {:.3} deg); {}\n",
                s.shaft,
                s.file_beta_deg.unwrap_or(f64::NAN),
                s.configuration
            );
        }
    }
    let _ = writeln!(
        o,
        "{:>9} {:>16} {:>6} {:>12} {:>12} {:>14} {:>14}",
        "beta (deg)",
        format!(
            "{} defl (um)",
            if paper { "int." } else { s.shaft.as_str() }
        ),
        "node",
        format!("{} max (N)", if paper { "F1" } else { m1.as_str() }),
        format!("{} max (N)", if paper { "F2" } else { m2.as_str() }),
        "(max-min)/mean1",
        "(max-min)/mean2"
    );
    for c in &s.cases {
        // no dynamics: "-" (not run), not a number
        let cell = |v: Option<f64>, w: usize, p: usize| match v {
            Some(x) => format!("{x:>w$.p$}"),
            None => format!("{:>w$}", "-"),
        };
        let _ = writeln!(
            o,
            "{:>9.0} {:>16.4} {:>6} {} {} {} {}",
            c.beta_deg,
            c.intermediate_max_deflection_m * 1e6,
            c.node,
            cell(c.mesh_max_n.map(|m| m[0]), 12, 2),
            cell(c.mesh_max_n.map(|m| m[1]), 12, 2),
            cell(c.fluctuation.map(|f| f[0]), 14, 3),
            cell(c.fluctuation.map(|f| f[1]), 14, 3)
        );
    }
    if !paper {
        let _ = writeln!(
            o,
            "\nminimum deflection of {} {:.4} um at {} deg; maximum {:.4} um at {} deg",
            s.shaft,
            s.min_deflection.1 * 1e6,
            s.min_deflection.0,
            s.max_deflection.1 * 1e6,
            s.max_deflection.0
        );
        if let Some(sp) = s.max_force_spread {
            let _ = writeln!(
                o,
                "spread of the max dynamic mesh force over the angles: {m1} {:.2}%, {m2} {:.2}%",
                100.0 * sp[0],
                100.0 * sp[1]
            );
        }
        return o;
    }
    let _ = writeln!(o, "\nminimum deflection {:.4} um at {} deg (paper {} um at {} deg); maximum {:.4} um at {} deg (paper {} um at {} deg)",
        s.min_deflection.1 * 1e6, s.min_deflection.0, paper::PHASE_MIN_DEFLECTION.1 * 1e6, paper::PHASE_MIN_DEFLECTION.0,
        s.max_deflection.1 * 1e6, s.max_deflection.0, paper::PHASE_MAX_DEFLECTION.1 * 1e6, paper::PHASE_MAX_DEFLECTION.0);
    if let Some(sp) = s.max_force_spread {
        let _ = writeln!(o, "spread of the max dynamic mesh force over the angles: stage 1 {:.2}% (paper < {}%), stage 2 {:.2}% (paper < {}%)",
            100.0 * sp[0], paper::PHASE_LOAD_FLUCTUATION_PCT[0], 100.0 * sp[1], paper::PHASE_LOAD_FLUCTUATION_PCT[1]);
    }
    o
}

/// Writes `phase_deflection.svg` and `phase_max_force.svg`.
pub fn plots(s: &PhaseStudy, dir: &Path) -> Result<()> {
    let paper = s.moved_shaft.is_none();
    Chart::new(
        &format!(
            "{} shaft maximum static deflection against phase angle ({} / {})",
            s.shaft, s.meshes[0], s.meshes[1]
        ),
        "phase angle beta (deg)",
        "deflection (um)",
    )
    .with(
        "model",
        s.cases
            .iter()
            .map(|c| (c.beta_deg, c.intermediate_max_deflection_m * 1e6))
            .collect(),
    )
    .write(&dir.join("phase_deflection.svg"))?;
    if s.cases.iter().all(|c| c.mesh_max_n.is_some()) {
        let mut c = Chart::new(
            "maximum dynamic mesh force against phase angle",
            "phase angle beta (deg)",
            "mesh force (N)",
        );
        for i in 0..2 {
            c = c.with(
                &if paper {
                    format!("stage {}", i + 1)
                } else {
                    s.meshes[i].clone()
                },
                s.cases
                    .iter()
                    .map(|k| (k.beta_deg, k.mesh_max_n.unwrap()[i]))
                    .collect(),
            );
        }
        c.write(&dir.join("phase_max_force.svg"))?;
    }
    Ok(())
}
