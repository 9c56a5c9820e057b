//! Speed sweep (seed Sections 7.3, 9): one dynamic run per input speed with a settled
//! window, the maximum and RMS dynamic mesh force per stage (and the bearing accelerations)
//! against speed, resonance peaks (local maxima above a prominence threshold) attributed to
//! the coincidence of a mesh harmonic k f_m (k = 1..=4, both stages) with a natural frequency,
//! and the interference (Campbell) diagram.
//!
//! Window per speed n (rpm), from the model's lowest elastic mode (f_1, Rayleigh ratio zeta_1,
//! decay time tau_1 = 1 / (zeta_1 2 pi f_1)) and the stage-2 mesh frequency f_m2(n):
//! transient = max(`transient_decay_times` tau_1, `transient_cycles` / f_m2), record =
//! `record_cycles` / f_m2. Time step: dt = min(simulation.time_step_s, 1 / (`steps_per_period`
//! f_top)) with f_top = min(4 f_m1, `f_cap_hz`): the highest mesh harmonic that can meet a
//! mode considered, resolved by `steps_per_period` steps. dt is never made larger than the
//! configured step.

use crate::config::Config;
use crate::dynamics::{run, RunOptions, Simulation};
use crate::error::{Error, Result};
use crate::gearbox::Gearbox;
use crate::plot::{Chart, Marker};
use crate::solve::modal::ModeKind;
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

mod report;
mod runs;

pub use report::{campbell, plots, table};
pub(crate) use runs::windowed_run;
pub use runs::Jump;
use runs::{continuation, independent_point, jumps};

/// Mesh harmonics considered in the attribution (k = 1..=K_MAX).
pub const K_MAX: usize = 4;

/// Sweep settings. Speeds in rpm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepOptions {
    /// First input speed (rpm).
    pub from_rpm: f64,
    /// Last input speed (rpm), included.
    pub to_rpm: f64,
    /// Speed step (rpm).
    pub step_rpm: f64,
    /// Transient >= this many decay times of the lowest mode (-). Default 1.5: the maxima
    /// change by < 3% between 1.3 and 6.4 decay times (checked at 700, 2200, 6500 rpm).
    pub transient_decay_times: f64,
    /// Transient >= this many stage-2 mesh cycles (-). Default 20.
    pub transient_cycles: f64,
    /// Recorded stage-2 mesh cycles (-). Default 50.
    pub record_cycles: f64,
    /// Time steps per period of the highest relevant mesh harmonic (-). Default 30.
    pub steps_per_period: f64,
    /// Highest natural frequency considered (Hz): attribution and dt. Default 10 kHz.
    pub f_cap_hz: f64,
    /// Peak prominence threshold (-): a peak must exceed the higher of its two bounding
    /// minima by this fraction of that minimum. Default 0.2 (scale-free, so one huge
    /// resonance does not hide the others; above the ~10% jitter of the windowed maxima).
    pub prominence: f64,
    /// Relative mismatch |k f_m - f_i| / f_i accepted in the attribution (-). Default 0.06.
    pub tolerance: f64,
    /// Independent speeds, or a continuation up, down or both ways.
    pub direction: Direction,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            from_rpm: 500.0,
            to_rpm: 10000.0,
            step_rpm: 50.0,
            transient_decay_times: 1.5,
            transient_cycles: 20.0,
            record_cycles: 50.0,
            steps_per_period: 30.0,
            f_cap_hz: 10_000.0,
            prominence: 0.2,
            tolerance: 0.06,
            direction: Direction::Independent,
        }
    }
}

/// Highest input speed a sweep or run-up accepts (rpm): the stage-1 mesh frequency is then
/// 60 kHz, six times the highest natural frequency the sweep considers.
pub const MAX_SWEEP_RPM: f64 = 1e5;
/// Most speeds of one sweep (-): ten times the 951 of the benchmark's sweep.
pub const MAX_SWEEP_SPEEDS: usize = 10_000;

/// Checks one input speed `v` (rpm) of a sweep or run-up, named `key` in errors: finite, > 0
/// and at most [`MAX_SWEEP_RPM`].
pub fn check_sweep_speed(key: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 && v <= MAX_SWEEP_RPM {
        Ok(())
    } else {
        Err(Error::invalid(
            key,
            v,
            format!("input speed (rpm): must be finite, > 0 and <= {MAX_SWEEP_RPM:e}"),
        ))
    }
}

impl SweepOptions {
    /// Checks a sweep as a user gives it: [`Self::check`], and at least two speeds.
    pub fn validate(&self) -> Result<()> {
        self.check()?;
        let span = self.to_rpm - self.from_rpm;
        if span == 0.0 {
            return Err(Error::invalid(
                "--to",
                self.to_rpm,
                "must be > --from (a sweep has at least two speeds)",
            ));
        }
        if self.speeds().len() < 2 {
            return Err(Error::invalid(
                "--step",
                self.step_rpm,
                format!("gives one speed: must be <= --to - --from = {span} rpm (a sweep has at least two speeds)"),
            ));
        }
        Ok(())
    }

    /// Checks the range and the window rule (one speed, from = to, is accepted: the studies
    /// run single points); errors name the command-line option. A sweep goes up from
    /// `from_rpm` to `to_rpm` (a downward continuation is `--direction down` over the same
    /// range).
    pub fn check(&self) -> Result<()> {
        check_sweep_speed("--from", self.from_rpm)?;
        check_sweep_speed("--to", self.to_rpm)?;
        if self.to_rpm < self.from_rpm {
            return Err(Error::invalid(
                "--to",
                self.to_rpm,
                format!(
                    "must be >= --from = {} rpm (a sweep goes up from --from to --to; sweep downwards with --direction down)",
                    self.from_rpm
                ),
            ));
        }
        if !(self.step_rpm.is_finite() && self.step_rpm > 0.0) {
            return Err(Error::invalid(
                "--step",
                self.step_rpm,
                "speed step (rpm): must be finite and > 0",
            ));
        }
        let n = ((self.to_rpm - self.from_rpm) / self.step_rpm + 1e-9).floor() + 1.0;
        if n > MAX_SWEEP_SPEEDS as f64 {
            return Err(Error::invalid(
                "--step",
                self.step_rpm,
                format!("gives {n:.0} speeds: at most {MAX_SWEEP_SPEEDS} (a larger step)"),
            ));
        }
        if !(self.record_cycles.is_finite()
            && self.record_cycles >= 1.0
            && self.record_cycles <= 1e4)
        {
            return Err(Error::invalid(
                "--record-cycles",
                self.record_cycles,
                "recorded stage-2 mesh cycles per speed: must be in [1, 1e4]",
            ));
        }
        if !(self.prominence.is_finite() && self.prominence >= 0.0) {
            return Err(Error::invalid(
                "--prominence",
                self.prominence,
                "peak prominence (fraction of the bounding minimum): must be finite and >= 0",
            ));
        }
        Ok(())
    }

    /// The speeds of the sweep.
    pub fn speeds(&self) -> Vec<f64> {
        let n = ((self.to_rpm - self.from_rpm) / self.step_rpm + 1e-9)
            .floor()
            .max(0.0) as usize;
        (0..=n)
            .map(|i| self.from_rpm + i as f64 * self.step_rpm)
            .collect()
    }
}

/// The simulated window and step at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Window {
    /// Time step (s).
    pub dt_s: f64,
    /// Discarded transient (s).
    pub transient_s: f64,
    /// Recorded window (s).
    pub record_s: f64,
}

/// The window rule of the module documentation for `gb` at `rpm`.
pub fn window(gb: &Gearbox, first_mode: (f64, f64), rpm: f64, opt: &SweepOptions) -> Window {
    let fm = gb.mesh_frequencies_hz(rpm);
    let fast = fm.iter().copied().fold(0.0, f64::max);
    let slow = fm.iter().copied().fold(f64::INFINITY, f64::min);
    let (f1, z1) = first_mode;
    let tau1 = 1.0 / (z1.max(1e-4) * 2.0 * std::f64::consts::PI * f1);
    let f_top = (K_MAX as f64 * fast).min(opt.f_cap_hz);
    Window {
        dt_s: gb
            .config
            .simulation
            .time_step_s
            .min(1.0 / (opt.steps_per_period * f_top)),
        transient_s: (opt.transient_decay_times * tau1).max(opt.transient_cycles / slow),
        record_s: opt.record_cycles / slow,
    }
}

/// Results at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct SweepPoint {
    /// Input speed (rpm).
    pub rpm: f64,
    /// Window used.
    pub window: Window,
    /// Maximum mesh force per mesh of the train (N).
    pub mesh_max_n: Vec<f64>,
    /// Mean mesh force per mesh (N).
    pub mesh_mean_n: Vec<f64>,
    /// RMS of the dynamic part (F - mean) per mesh (N).
    pub mesh_dynamic_rms_n: Vec<f64>,
    /// RMS radial acceleration per bearing, sqrt(rms_v^2 + rms_w^2) (m/s^2).
    pub bearing_accel_rms_m_s2: Vec<f64>,
    /// Contact loss (separation, or negative force of the linear model) in any mesh.
    pub contact_loss: bool,
    /// How the teeth touched per mesh.
    pub contact: Vec<PointContact>,
    /// The linear model's response grew without bound here (parametric instability): the
    /// force values are NaN (null in JSON), not a peak.
    pub unstable: bool,
}

/// Contact at one speed of one stage.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
pub struct PointContact {
    /// Fraction of the recorded window without drive-flank contact (-).
    pub separation_fraction: f64,
    /// Separations (drive-flank contact lost) per second (1/s).
    pub separations_per_s: f64,
    /// Back-flank impacts per second (1/s).
    pub back_impacts_per_s: f64,
    /// "no impact", "single-sided impacts" (drive flank only) or "double-sided impacts"
    /// (back flank too).
    pub regime: &'static str,
}

impl PointContact {
    /// From a stage's contact report over a window of `duration_s` s.
    pub fn of(c: &crate::dynamics::run::ContactReport, duration_s: f64) -> PointContact {
        let per_s = |n: u64| {
            if duration_s > 0.0 {
                n as f64 / duration_s
            } else {
                0.0
            }
        };
        PointContact {
            separation_fraction: c.separation_fraction,
            separations_per_s: per_s(c.separations),
            back_impacts_per_s: per_s(c.back_impacts),
            regime: regime(c.separations, c.back_impacts),
        }
    }
}

/// The impact regime of Kahraman & Singh from the counts of a window.
pub fn regime(separations: u64, back_impacts: u64) -> &'static str {
    if back_impacts > 0 {
        "double-sided impacts"
    } else if separations > 0 {
        "single-sided impacts"
    } else {
        "no impact"
    }
}

/// Direction of a continuation sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Every speed from the static solution, in parallel (no memory of the last speed).
    Independent,
    /// From the lowest speed up, the state carried from each speed to the next.
    Up,
    /// From the highest speed down, the state carried.
    Down,
    /// Up, then down: both branches of a softening resonance.
    Both,
}

/// A coincidence of a mesh harmonic with a natural frequency at a given speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Coincidence {
    /// Position of the mesh in the train (1-based).
    pub stage: usize,
    /// Name of the mesh.
    pub mesh: String,
    /// Its mesh-frequency line ("f_m1", "f_m(NAME)").
    pub line: String,
    /// Harmonic k.
    pub k: usize,
    /// Mode order (1-based).
    pub mode: usize,
    /// Natural frequency (Hz).
    pub mode_hz: f64,
    /// Mode kind code (RV/LV/TV).
    pub kind: String,
    /// k f_m at the speed (Hz).
    pub excitation_hz: f64,
    /// (k f_m - f_i) / f_i (-).
    pub mismatch: f64,
    /// Exact coincidence speed 60 f_i / (k z) (rpm).
    pub coincidence_rpm: f64,
}

/// One mesh's order: its frequency per input speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshOrder {
    /// Name of the mesh.
    pub mesh: String,
    /// Its mesh-frequency line ("f_m1", "f_m(NAME)").
    pub line: String,
    /// Mesh cycles per input revolution (-): the mesh frequency is this times the input
    /// speed in rev/s (Hz).
    pub cycles_per_input_rev: f64,
}

/// The orders of the meshes `names` with `cycles_per_rev` cycles per input revolution.
pub fn mesh_orders(names: &[String], cycles_per_rev: &[f64]) -> Vec<MeshOrder> {
    names
        .iter()
        .zip(cycles_per_rev)
        .enumerate()
        .map(|(i, (n, c))| MeshOrder {
            mesh: n.clone(),
            line: crate::studies::spectra::mesh_line(n, i),
            cycles_per_input_rev: *c,
        })
        .collect()
}

/// One line of the Campbell (interference) diagram: harmonic k of a mesh's frequency against
/// the input speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CampbellLine {
    /// Name of the mesh.
    pub mesh: String,
    /// The line as in the spectra ("f_m1", "3 f_m(NAME)").
    pub line: String,
    /// Harmonic k (-).
    pub harmonic: usize,
    /// Input speeds (rpm).
    pub rpm: Vec<f64>,
    /// k f_m at each speed (Hz).
    pub frequency_hz: Vec<f64>,
}

/// The harmonics 1..=`harmonics` of every mesh of `orders` at the input speeds `rpm` (rpm).
pub fn campbell_lines(orders: &[MeshOrder], harmonics: usize, rpm: &[f64]) -> Vec<CampbellLine> {
    let mut out = Vec::new();
    for o in orders {
        for k in 1..=harmonics {
            out.push(CampbellLine {
                mesh: o.mesh.clone(),
                line: if k == 1 {
                    o.line.clone()
                } else {
                    format!("{k} {}", o.line)
                },
                harmonic: k,
                rpm: rpm.to_vec(),
                frequency_hz: rpm
                    .iter()
                    .map(|n| k as f64 * o.cycles_per_input_rev * n / 60.0)
                    .collect(),
            });
        }
    }
    out
}

/// A natural frequency for the attribution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeLine {
    /// Order (1-based).
    pub order: usize,
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// RV / LV / TV.
    pub kind: String,
    /// Share of the strain energy in the meshes (-): a mode a mesh can excite has a share.
    pub mesh_energy_share: f64,
}

/// Every coincidence k f_m(rpm) ~ f_i within `tolerance` (relative), best first.
/// `cycles_per_rev` are the mesh cycles per input revolution of each mesh of the train,
/// `meshes` their names (in the train's order).
pub fn attribute(
    rpm: f64,
    cycles_per_rev: impl AsRef<[f64]>,
    meshes: &[String],
    modes: &[ModeLine],
    tolerance: f64,
) -> Vec<Coincidence> {
    let cycles_per_rev = cycles_per_rev.as_ref();
    let name = |s: usize| {
        meshes
            .get(s)
            .cloned()
            .unwrap_or_else(|| format!("mesh{}", s + 1))
    };
    let mut out = Vec::new();
    for (s, c) in cycles_per_rev.iter().enumerate() {
        for k in 1..=K_MAX {
            let f = k as f64 * c * rpm / 60.0;
            for m in modes {
                let mis = (f - m.frequency_hz) / m.frequency_hz;
                if mis.abs() <= tolerance {
                    out.push(Coincidence {
                        stage: s + 1,
                        mesh: name(s),
                        line: crate::studies::spectra::mesh_line(&name(s), s),
                        k,
                        mode: m.order,
                        mode_hz: m.frequency_hz,
                        kind: m.kind.clone(),
                        excitation_hz: f,
                        mismatch: mis,
                        coincidence_rpm: 60.0 * m.frequency_hz / (k as f64 * c),
                    });
                }
            }
        }
    }
    // Best first: the modes a mesh couples to strongly, then the smallest mismatch.
    let share = |o: usize| {
        modes
            .iter()
            .find(|m| m.order == o)
            .map(|m| m.mesh_energy_share)
            .unwrap_or(0.0)
    };
    out.sort_by(|a, b| {
        let sa = a.mismatch.abs() / (0.05 + share(a.mode));
        let sb = b.mismatch.abs() / (0.05 + share(b.mode));
        sa.total_cmp(&sb)
    });
    out
}

/// A local maximum of a curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurvePeak {
    /// Index into the speeds.
    pub index: usize,
    /// Speed (rpm), refined by a parabola through the three points around the maximum.
    pub rpm: f64,
    /// Value at the peak.
    pub value: f64,
    /// Prominence (-): value / (higher of the two bounding minima) - 1.
    pub prominence: f64,
}

/// Local maxima of `y(x)` (y > 0) that exceed the higher of their two bounding minima by at
/// least `fraction` of it, by speed. End points are not peaks.
pub fn find_peaks(x: &[f64], y: &[f64], fraction: f64) -> Vec<CurvePeak> {
    let n = y.len();
    if n < 3 {
        return vec![];
    }
    let mut out = Vec::new();
    for i in 1..n - 1 {
        if !(y[i] > y[i - 1] && y[i] >= y[i + 1]) {
            continue;
        }
        // lowest point on each side before the curve rises above y[i]
        let mut left = y[i];
        for j in (0..i).rev() {
            if y[j] > y[i] {
                break;
            }
            left = left.min(y[j]);
        }
        let mut right = y[i];
        for &v in &y[i + 1..] {
            if v > y[i] {
                break;
            }
            right = right.min(v);
        }
        let base = left.max(right);
        let prom = if base > 0.0 {
            y[i] / base - 1.0
        } else {
            f64::INFINITY
        };
        if prom >= fraction && y[i] > base {
            let (a, b, c) = (y[i - 1], y[i], y[i + 1]);
            let den = a - 2.0 * b + c;
            let shift = if den.abs() > 0.0 {
                (0.5 * (a - c) / den).clamp(-0.5, 0.5)
            } else {
                0.0
            };
            let h = x[i + 1] - x[i];
            out.push(CurvePeak {
                index: i,
                rpm: x[i] + shift * h,
                value: y[i],
                prominence: prom,
            });
        }
    }
    out
}

/// A curve over speed with its peaks and their attribution.
#[derive(Debug, Clone, Serialize)]
pub struct SweepCurve {
    /// Name, e.g. "stage 1 dynamic RMS".
    pub name: String,
    /// Unit.
    pub unit: String,
    /// Values per speed.
    pub values: Vec<f64>,
    /// Resonance peaks, with the coincidences near each (best first).
    pub peaks: Vec<AttributedPeak>,
}

/// A peak and what it is attributed to.
#[derive(Debug, Clone, Serialize)]
pub struct AttributedPeak {
    /// The peak.
    pub peak: CurvePeak,
    /// Coincidences within the tolerance, best first (empty: unattributed).
    pub coincidences: Vec<Coincidence>,
}

impl AttributedPeak {
    /// "k f_mS = f_i (kind, f Hz)" of the best coincidence, or "-".
    pub fn label(&self) -> String {
        match self.coincidences.first() {
            Some(c) => format!(
                "{} {} ~ f_{} ({} {:.0} Hz)",
                c.k, c.line, c.mode, c.kind, c.mode_hz
            ),
            None => "-".into(),
        }
    }
}

/// A whole sweep.
#[derive(Debug, Clone, Serialize)]
pub struct SweepResult {
    /// Configuration summary.
    pub configuration: String,
    /// Input speeds (rpm).
    pub rpm: Vec<f64>,
    /// How the speeds were visited.
    pub direction: Direction,
    /// Per-speed results (ascending speed): the independent runs, or the up (or down)
    /// continuation.
    pub points: Vec<SweepPoint>,
    /// The down branch of a `both` continuation (ascending speed), else empty.
    pub down_points: Vec<SweepPoint>,
    /// Jumps of the continuation branches (empty for independent speeds).
    pub jumps: Vec<Jump>,
    /// Natural frequencies used in the attribution (<= f_cap).
    pub modes: Vec<ModeLine>,
    /// Mesh names, in the train's order.
    pub meshes: Vec<String>,
    /// Mesh cycles per input revolution of each mesh of the train (-).
    pub cycles_per_rev: Vec<f64>,
    /// The mesh orders: per mesh its name, line and cycles per input revolution.
    pub mesh_orders: Vec<MeshOrder>,
    /// The Campbell lines: every harmonic k = 1..=4 of every mesh's frequency at each speed.
    pub campbell_lines: Vec<CampbellLine>,
    /// Ball passes per input revolution of each shaft's bearings, by shaft name (-), for the
    /// shafts whose bearings have a stiffness fluctuation.
    pub ball_pass_per_rev: Vec<(String, f64)>,
    /// Curves: maximum and dynamic RMS mesh force of each mesh ("stage 1 max", "NAME dynamic
    /// RMS"), mean bearing acceleration RMS, the down branch's maxima.
    pub curves: Vec<SweepCurve>,
    /// Total Newmark steps.
    pub steps: u64,
}

impl SweepResult {
    /// The curve called `name`.
    pub fn curve(&self, name: &str) -> Option<&SweepCurve> {
        self.curves.iter().find(|c| c.name == name)
    }

    /// Distinct resonance speeds of the mesh-force curves (peaks within 1.5 steps merged,
    /// the most prominent kept), ascending.
    pub fn resonance_speeds(&self) -> Vec<AttributedPeak> {
        let step = if self.rpm.len() > 1 {
            self.rpm[1] - self.rpm[0]
        } else {
            1.0
        };
        let mut all: Vec<(f64, AttributedPeak)> = Vec::new();
        for c in self.curves.iter().filter(|c| c.unit == "N") {
            for p in &c.peaks {
                all.push((p.peak.prominence, p.clone()));
            }
        }
        all.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut kept: Vec<AttributedPeak> = Vec::new();
        for (_, p) in all {
            if kept
                .iter()
                .all(|k| (k.peak.rpm - p.peak.rpm).abs() > 1.5 * step)
            {
                kept.push(p);
            }
        }
        kept.sort_by(|a, b| a.peak.rpm.total_cmp(&b.peak.rpm));
        kept
    }
}

/// Mode lines of `gb` up to `f_cap_hz`.
pub fn mode_lines(gb: &Gearbox, f_cap_hz: f64) -> Result<(Vec<ModeLine>, (f64, f64))> {
    let m = gb.modes()?;
    let first = m
        .modes
        .first()
        .map(|x| (x.frequency_hz, x.damping_ratio))
        .unwrap_or((100.0, 0.02));
    let lines = m
        .modes
        .iter()
        .filter(|x| x.frequency_hz <= f_cap_hz)
        .map(|x| ModeLine {
            order: x.order,
            frequency_hz: x.frequency_hz,
            kind: match x.kind {
                ModeKind::Torsional => "RV",
                ModeKind::Lateral => "LV",
                ModeKind::Translational => "TV",
            }
            .into(),
            mesh_energy_share: x.mesh_energy_share,
        })
        .collect();
    Ok((lines, first))
}

/// Runs the sweep of `base` over `opt.speeds()` in parallel. `progress(done, total)` after
/// each speed.
pub fn sweep(
    base: &Config,
    opt: &SweepOptions,
    progress: Option<&(dyn Fn(usize, usize) + Sync)>,
) -> Result<SweepResult> {
    opt.check()?;
    let gb0 = Gearbox::new(base)?;
    let (modes, first) = mode_lines(&gb0, opt.f_cap_hz)?;
    let speeds = opt.speeds();
    let done = AtomicUsize::new(0);
    let total = match opt.direction {
        Direction::Both => 2 * speeds.len(),
        _ => speeds.len(),
    };
    let tick = || {
        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(f) = progress {
            f(n, total);
        }
    };
    let mut steps = 0;
    let (points, down_points) = match opt.direction {
        Direction::Independent => {
            let results: Vec<Result<(SweepPoint, u64)>> = speeds
                .par_iter()
                .map(|&rpm| {
                    let r = independent_point(base, &gb0, first, rpm, opt);
                    tick();
                    r
                })
                .collect();
            let mut points = Vec::with_capacity(speeds.len());
            for r in results {
                let (p, s) = r?;
                steps += s;
                points.push(p);
            }
            (points, Vec::new())
        }
        Direction::Up | Direction::Down | Direction::Both => {
            let up: Vec<f64> = speeds.clone();
            let down: Vec<f64> = speeds.iter().rev().copied().collect();
            let first_run = if opt.direction == Direction::Down {
                &down
            } else {
                &up
            };
            let (mut a, sa) = continuation(base, &gb0, first, first_run, opt, &tick)?;
            steps += sa;
            a.sort_by(|x, y| x.rpm.total_cmp(&y.rpm));
            let b = if opt.direction == Direction::Both {
                let (mut b, sb) = continuation(base, &gb0, first, &down, opt, &tick)?;
                steps += sb;
                b.sort_by(|x, y| x.rpm.total_cmp(&y.rpm));
                b
            } else {
                Vec::new()
            };
            (a, b)
        }
    };
    let cycles = gb0.mesh_cycles_per_input_rev();
    let names: Vec<String> = gb0.train.meshes.iter().map(|m| m.name.clone()).collect();
    let orders = mesh_orders(&names, &cycles);
    let mk = |name: &str, unit: &str, values: Vec<f64>| {
        let peaks = find_peaks(&speeds, &values, opt.prominence)
            .into_iter()
            .map(|p| AttributedPeak {
                coincidences: attribute(p.rpm, &cycles, &names, &modes, opt.tolerance),
                peak: p,
            })
            .collect();
        SweepCurve {
            name: name.into(),
            unit: unit.into(),
            values,
            peaks,
        }
    };
    let nb = points
        .first()
        .map(|p| p.bearing_accel_rms_m_s2.len())
        .unwrap_or(0)
        .max(1);
    let labels: Vec<String> = gb0
        .train
        .meshes
        .iter()
        .map(|m| crate::report::mesh_label(&m.name))
        .collect();
    let mut curves = Vec::new();
    for (i, l) in labels.iter().enumerate() {
        curves.push(mk(
            &format!("{l} max"),
            "N",
            points.iter().map(|p| p.mesh_max_n[i]).collect(),
        ));
    }
    for (i, l) in labels.iter().enumerate() {
        curves.push(mk(
            &format!("{l} dynamic RMS"),
            "N",
            points.iter().map(|p| p.mesh_dynamic_rms_n[i]).collect(),
        ));
    }
    curves.push(mk(
        "bearing acceleration RMS",
        "m/s^2",
        points
            .iter()
            .map(|p| {
                (p.bearing_accel_rms_m_s2.iter().map(|a| a * a).sum::<f64>() / nb as f64).sqrt()
            })
            .collect(),
    ));
    if !down_points.is_empty() {
        for (i, l) in labels.iter().enumerate() {
            curves.push(mk(
                &format!("{l} max (down)"),
                "N",
                down_points.iter().map(|p| p.mesh_max_n[i]).collect(),
            ));
        }
    }
    let jumps = jumps(&points, &down_points, opt.direction);
    let lines = campbell_lines(&orders, K_MAX, &speeds);
    Ok(SweepResult {
        campbell_lines: lines,
        configuration: super::config_summary(base),
        direction: opt.direction,
        rpm: speeds,
        points,
        down_points,
        jumps,
        modes,
        mesh_orders: orders,
        meshes: names,
        cycles_per_rev: cycles,
        // the shafts whose bearings vary (no line where nothing excites one)
        ball_pass_per_rev: gb0
            .train
            .shafts
            .iter()
            .enumerate()
            .filter(|(i, _)| {
                gb0.system
                    .bearings
                    .iter()
                    .zip(&gb0.train.bearings)
                    .any(|(b, r)| b.at.shaft == *i && r.stiffness.amplitude() > 0.0)
            })
            .map(|(i, s)| (s.name.clone(), gb0.ball_pass_frequencies_hz(60.0)[i]))
            .collect(),
        curves,
        steps,
    })
}
