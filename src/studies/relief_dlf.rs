//! The dynamic load factor (largest dynamic mesh force over the static one) against the tip
//! relief amount, with both stages on the `ltca` mesh model: at 500 rpm and at the largest
//! resonance below 5000 rpm, which a speed sweep of the unmodified gears finds.
//!
//! Relief: long linear tip relief on both gears of both stages, each stage's amount a
//! multiple of its single-pair deflection at the pitch point under the static load (Harris's
//! design rule puts the optimum near 1). Each run is windowed as a sweep point
//! ([`super::sweep::window`]): settled transient, 50 stage-2 mesh cycles recorded.

use super::ltca::{nominal_pinion_torque_n_m, pair_deflection_at_pitch_m, stage_ltca};
use super::sweep::{self, SweepOptions};
use crate::config::build::STAGES;
use crate::config::{Config, MeshModel};
use crate::error::{Error, Result};
use crate::excitation::ltca::{GearFlanks, ReliefShape};
use crate::gearbox::Gearbox;
use crate::plot::{Chart, Legend, Marker};
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

/// Relief amounts of the study as multiples of the pair deflection (-).
pub const RELIEF_FACTORS: [f64; 11] = [0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0];

/// Options of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct ReliefDlfOptions {
    /// The low speed (rpm).
    pub low_rpm: f64,
    /// The resonance is searched in [low_rpm, below_rpm] (rpm).
    pub below_rpm: f64,
    /// Speed step of that sweep (rpm).
    pub sweep_step_rpm: f64,
    /// Relief amounts as multiples of each stage's pair deflection (-), >= 0.
    pub factors: Vec<f64>,
    /// Window settings of the runs (and of the sweep).
    pub sweep: SweepOptions,
}

impl Default for ReliefDlfOptions {
    fn default() -> Self {
        ReliefDlfOptions {
            low_rpm: 500.0,
            below_rpm: 5000.0,
            sweep_step_rpm: 50.0,
            factors: RELIEF_FACTORS.to_vec(),
            sweep: SweepOptions::default(),
        }
    }
}

/// One relief amount at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct ReliefDlfPoint {
    /// Relief as a multiple of the pair deflection (-).
    pub factor: f64,
    /// Tip relief per stage, on both of its gears (m).
    pub relief_m: [f64; 2],
    /// Dynamic load factor per stage (-).
    pub dlf: [f64; 2],
    /// Fraction of the recorded time without drive-flank contact per stage (-).
    pub separation_fraction: [f64; 2],
}

/// The study at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct ReliefDlfSpeed {
    /// Input speed (rpm).
    pub rpm: f64,
    /// One point per relief amount.
    pub points: Vec<ReliefDlfPoint>,
    /// Per stage: the relief factor of the smallest DLF (-), that DLF (-), and its change
    /// from the unmodified gears (%).
    pub best: [(f64, f64, f64); 2],
}

/// The whole study.
#[derive(Debug, Clone, Serialize)]
pub struct ReliefDlfStudy {
    /// Static mesh force per stage (N).
    pub static_force_n: [f64; 2],
    /// Pair deflection at the pitch point under the static force, per stage (m).
    pub pair_deflection_m: [f64; 2],
    /// The resonance: speed (rpm), stage (1 or 2) and the unmodified gears' DLF there, from
    /// the sweep.
    pub resonance: (f64, usize, f64),
    /// Speeds of the sweep and their DLF per stage (unmodified gears).
    pub sweep_rpm: Vec<f64>,
    /// DLF per stage along the sweep (-).
    pub sweep_dlf: [Vec<f64>; 2],
    /// The low speed and the resonance.
    pub speeds: Vec<ReliefDlfSpeed>,
    /// Newmark steps of the sweep and the runs.
    pub steps: u64,
}

/// `base` with both stages on the `ltca` model and long linear tip relief of `factor` times
/// each stage's pair deflection on all four gears; the flank errors of `base` are kept.
fn with_relief(base: &Config, deflection: [f64; 2], factor: f64) -> Config {
    let mut c = base.clone();
    c.mesh.stage1.model = MeshModel::Ltca;
    c.mesh.stage2.model = MeshModel::Ltca;
    let gears = [
        (&mut c.gear.pinion1, 0),
        (&mut c.gear.gear1, 0),
        (&mut c.gear.pinion2, 1),
        (&mut c.gear.gear2, 1),
    ];
    for (g, stage) in gears {
        g.tip_relief.amount_m = factor * deflection[stage];
        g.tip_relief.start_roll_angle_rad = 0.0;
        g.tip_relief.start_diameter_m = 0.0;
        g.tip_relief.start_length_m = 0.0;
        g.tip_relief.shape = ReliefShape::Linear;
    }
    c
}

/// Runs `c` at `rpm` windowed as a sweep point; DLF and separation fraction per stage.
fn point(
    c: &Config,
    gb0: &Gearbox,
    first: (f64, f64),
    rpm: f64,
    o: &SweepOptions,
) -> Result<([f64; 2], [f64; 2], u64)> {
    let (_, _, r) = sweep::windowed_run(c, gb0, first, rpm, o)?;
    let r = r?;
    let dlf = [
        r.stages[0].dynamic_load_factor,
        r.stages[1].dynamic_load_factor,
    ];
    let sep = [
        r.stages[0].contact.separation_fraction,
        r.stages[1].contact.separation_fraction,
    ];
    Ok((dlf, sep, r.steps))
}

/// Runs the study on `base` (its load and gears; the mesh models are set to `ltca`).
pub fn relief_dlf(base: &Config, o: &ReliefDlfOptions) -> Result<ReliefDlfStudy> {
    if o.factors.is_empty() || o.factors.iter().any(|f| !(f.is_finite() && *f >= 0.0)) {
        return Err(Error::invalid(
            "relief factors",
            format!("{:?}", o.factors),
            "must be one or more finite numbers >= 0",
        ));
    }
    if !(o.low_rpm > 0.0 && o.below_rpm > o.low_rpm + 2.0 * o.sweep_step_rpm) {
        return Err(Error::invalid(
            "speed range",
            format!("{}..{} rpm", o.low_rpm, o.below_rpm),
            "the resonance search needs 0 < low < below - 2 steps",
        ));
    }
    let mut deflection = [0.0; 2];
    let mut static_force = [0.0; 2];
    for i in 0..2 {
        let perfect = GearFlanks::default();
        let a = stage_ltca(base, i, [&perfect, &perfect])?;
        static_force[i] = a.force_from_pinion_torque(nominal_pinion_torque_n_m(base, i));
        deflection[i] = pair_deflection_at_pitch_m(&a, static_force[i]);
    }
    // the resonance of the unmodified gears
    let plain = with_relief(base, deflection, 0.0);
    let sw = sweep::sweep(
        &plain,
        &SweepOptions {
            from_rpm: o.low_rpm,
            to_rpm: o.below_rpm,
            step_rpm: o.sweep_step_rpm,
            ..o.sweep
        },
        None,
    )?;
    let mut steps = sw.steps;
    let sweep_dlf: [Vec<f64>; 2] = std::array::from_fn(|i| {
        sw.points
            .iter()
            .map(|p| p.mesh_max_n[i] / static_force[i])
            .collect()
    });
    let mut resonance: Option<(f64, usize, f64)> = None;
    for i in 0..STAGES.len() {
        let curve = format!("stage {} max", i + 1);
        for p in sw
            .curve(&curve)
            .map(|c| c.peaks.clone())
            .unwrap_or_default()
        {
            let interior = p.peak.index > 0 && p.peak.index + 1 < sw.rpm.len();
            let dlf = p.peak.value / static_force[i];
            if interior && resonance.is_none_or(|r| dlf > r.2) {
                resonance = Some((p.peak.rpm, i + 1, dlf));
            }
        }
    }
    let resonance = resonance.ok_or_else(|| {
        Error::Numerical(format!(
            "no resonance peak of the mesh forces between {} and {} rpm",
            o.low_rpm, o.below_rpm
        ))
    })?;
    let gb0 = Gearbox::new(&plain)?;
    super::paper_layout_file_only(&gb0, "relief-dlf", "")?;
    let (_, first) = sweep::mode_lines(&gb0, o.sweep.f_cap_hz)?;
    let mut speeds = Vec::new();
    for rpm in [o.low_rpm, resonance.0] {
        let runs: Vec<Result<(ReliefDlfPoint, u64)>> = o
            .factors
            .par_iter()
            .map(|&f| {
                let c = with_relief(base, deflection, f);
                let (dlf, sep, n) = point(&c, &gb0, first, rpm, &o.sweep)?;
                let p = ReliefDlfPoint {
                    factor: f,
                    relief_m: [f * deflection[0], f * deflection[1]],
                    dlf,
                    separation_fraction: sep,
                };
                Ok((p, n))
            })
            .collect();
        let mut points = Vec::with_capacity(runs.len());
        for r in runs {
            let (p, n) = r?;
            steps += n;
            points.push(p);
        }
        let zero = points.iter().find(|p| p.factor == 0.0).map(|p| p.dlf);
        let best = std::array::from_fn(|i| {
            let b = points
                .iter()
                .min_by(|a, b| a.dlf[i].total_cmp(&b.dlf[i]))
                .expect("at least one factor");
            let change = zero.map_or(f64::NAN, |z| 100.0 * (b.dlf[i] / z[i] - 1.0));
            (b.factor, b.dlf[i], change)
        });
        speeds.push(ReliefDlfSpeed { rpm, points, best });
    }
    Ok(ReliefDlfStudy {
        static_force_n: static_force,
        pair_deflection_m: deflection,
        resonance,
        sweep_rpm: sw.rpm.clone(),
        sweep_dlf,
        speeds,
        steps,
    })
}

/// The study as a Markdown table: one row per relief amount, DLF per stage at both speeds.
pub fn table(s: &ReliefDlfStudy) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Long linear tip relief on both gears of each stage, amount = factor x the stage's pair deflection at the pitch point under the static load ({:.2} / {:.2} um for {:.1} / {:.1} N); both stages on the loaded tooth contact analysis mesh model. Resonance: the sweep of the unmodified gears {:.0}-{:.0} rpm has its largest DLF, {:.2} (stage {}), at {:.0} rpm.\n",
        s.pair_deflection_m[0] * 1e6,
        s.pair_deflection_m[1] * 1e6,
        s.static_force_n[0],
        s.static_force_n[1],
        s.sweep_rpm.first().copied().unwrap_or(0.0),
        s.sweep_rpm.last().copied().unwrap_or(0.0),
        s.resonance.2,
        s.resonance.1,
        s.resonance.0
    );
    let mut head = vec![
        "relief factor (-)".to_string(),
        "relief stage 1 / 2 (um)".to_string(),
    ];
    for sp in &s.speeds {
        head.push(format!("DLF stage 1 at {:.0} rpm", sp.rpm));
        head.push(format!("DLF stage 2 at {:.0} rpm", sp.rpm));
    }
    let _ = writeln!(out, "| {} |", head.join(" | "));
    let _ = writeln!(out, "|{}", "---|".repeat(head.len()));
    let n = s.speeds.first().map(|x| x.points.len()).unwrap_or(0);
    for k in 0..n {
        let p0 = &s.speeds[0].points[k];
        let mut cells = vec![
            format!("{:.2}", p0.factor),
            format!("{:.2} / {:.2}", p0.relief_m[0] * 1e6, p0.relief_m[1] * 1e6),
        ];
        for sp in &s.speeds {
            let p = &sp.points[k];
            for i in 0..2 {
                let sep = p.separation_fraction[i];
                cells.push(if sep > 0.0 {
                    format!("{:.3} (apart {:.0}%)", p.dlf[i], 100.0 * sep)
                } else {
                    format!("{:.3}", p.dlf[i])
                });
            }
        }
        let _ = writeln!(out, "| {} |", cells.join(" | "));
    }
    let _ = writeln!(out);
    for sp in &s.speeds {
        for i in 0..2 {
            let (f, d, ch) = sp.best[i];
            let _ = writeln!(
                out,
                "- {:.0} rpm, stage {}: smallest DLF {:.3} at relief factor {:.2} ({:.2} um), {:+.1}% from the unmodified gears.",
                sp.rpm,
                i + 1,
                d,
                f,
                f * s.pair_deflection_m[i] * 1e6,
                ch
            );
        }
    }
    out
}

/// The plot `relief_dlf.svg` (and `.png`) in `dir`: DLF against relief factor, one curve per
/// stage and speed.
pub fn plot(s: &ReliefDlfStudy, dir: &Path) -> Result<()> {
    let mut c = Chart::new(
        "dynamic load factor against tip relief (both gears, long linear)",
        "tip relief / pair deflection at the static load (-)",
        "dynamic load factor max F / F_static (-)",
    );
    for sp in &s.speeds {
        for i in 0..2 {
            c = c.with(
                &format!("stage {}, {:.0} rpm", i + 1, sp.rpm),
                sp.points.iter().map(|p| (p.factor, p.dlf[i])).collect(),
            );
        }
    }
    c.markers.push(Marker {
        label: "Harris: relief = deflection".into(),
        x: 1.0,
    });
    c.legend = Legend::UpperRight;
    c.size = (900, 560);
    c.write(&dir.join("relief_dlf.svg"))
}

/// Headline of the paper report's extension section: per speed and stage, the relief factor
/// of the smallest DLF (-), that DLF (-) and its change from the unmodified gears (%).
#[derive(Debug, Clone, Serialize)]
pub struct ReliefSummary {
    /// Resonance speed used (rpm).
    pub resonance_rpm: f64,
    /// (speed rpm, stage 1 or 2, best factor, best DLF, change %).
    pub best: Vec<(f64, usize, f64, f64, f64)>,
    /// Per stage: the Harris map's torque of the smallest peak-to-peak TE for the relief
    /// nearest the pair deflection (N m), and the nominal pinion torque (N m).
    pub harris_optimum_n_m: [(f64, f64); 2],
}

/// The extension section of `gearbox paper`: the Harris map of both stages and the DLF
/// against tip relief, appended to `md`, plots into `out`. Returns its summary and the
/// Newmark steps taken.
pub fn paper_section(
    base: &Config,
    out: &Path,
    md: &mut String,
    o: &ReliefDlfOptions,
) -> Result<(ReliefSummary, u64)> {
    use super::ltca::{harris_map, harris_plot, harris_table, HarrisOptions};
    let _ = writeln!(
        md,
        "## Extension: tooth microgeometry and the dynamic load factor (not in the paper)\n"
    );
    let _ = writeln!(md, "Loaded tooth contact analysis of each stage with long linear tip relief on both gears. The Harris map: peak-to-peak loaded transmission error against pinion torque, one curve per relief amount.\n");
    let mut harris_optimum = [(0.0, 0.0); 2];
    for stage in 0..2 {
        let h = harris_map(
            base,
            &HarrisOptions {
                stage,
                ..HarrisOptions::default()
            },
        )?;
        harris_plot(&h, out)?;
        let near = h
            .curves
            .iter()
            .min_by(|a, b| {
                (a.relief_m - h.pair_deflection_at_nominal_m)
                    .abs()
                    .total_cmp(&(b.relief_m - h.pair_deflection_at_nominal_m).abs())
            })
            .map(|c| c.best_torque_n_m)
            .unwrap_or(f64::NAN);
        harris_optimum[stage] = (near, h.nominal_pinion_torque_n_m);
        let _ = writeln!(
            md,
            "```\n{}```\n\nStage {}: with the relief equal to the pair deflection the smallest peak-to-peak TE is at {:.2} N m (nominal {:.2} N m).\n\n![](harris_stage{}.svg)\n",
            harris_table(&h),
            stage + 1,
            near,
            h.nominal_pinion_torque_n_m,
            stage + 1
        );
    }
    let s = relief_dlf(base, o)?;
    plot(&s, out)?;
    let _ = writeln!(
        md,
        "### Dynamic load factor against tip relief\n\n{}\n![](relief_dlf.svg)\n",
        table(&s)
    );
    let mut best = Vec::new();
    for sp in &s.speeds {
        for i in 0..2 {
            let (f, d, ch) = sp.best[i];
            best.push((sp.rpm, i + 1, f, d, ch));
        }
    }
    Ok((
        ReliefSummary {
            resonance_rpm: s.resonance.0,
            best,
            harris_optimum_n_m: harris_optimum,
        },
        s.steps,
    ))
}
