//! Run-up: the input speed ramped linearly in the speed drive, the mesh forces analysed as
//! short-time spectra against speed (waterfall) and order-tracked at each mesh harmonic.
//!
//! Order tracking is synchronous demodulation with the mesh phase: the amplitude of harmonic
//! k of stage s in a frame is 2 |sum w_i (x_i - mean) exp(-i k c_s phi_i)| / sum w_i with Hann
//! weights w_i, the input angle phi_i (rad) and c_s mesh cycles per input revolution, so it
//! follows the harmonic however fast the speed changes inside the frame.

use crate::config::{Config, Drive};
use crate::dynamics::{ContactState, Simulation};
use crate::error::{Error, Result};
use crate::gearbox::Gearbox;
use crate::plot::{Chart, ColourMap, Legend, Marker, Series, Style};
use crate::solve::spectrum;
use serde::Serialize;
use std::f64::consts::PI;
use std::fmt::Write;
use std::path::Path;

/// What `gearbox runup` computes.
#[derive(Debug, Clone, Copy)]
pub struct RunupOptions {
    /// Input speed at the start of the ramp (rpm).
    pub from_rpm: f64,
    /// Input speed at the end of the ramp (rpm).
    pub to_rpm: f64,
    /// Ramp duration (s).
    pub duration_s: f64,
    /// Time at the start speed before the ramp, not analysed (s): the start transient.
    pub settle_s: f64,
    /// Mesh harmonics tracked per stage (k = 1..=orders).
    pub orders: usize,
}

impl Default for RunupOptions {
    fn default() -> Self {
        RunupOptions {
            from_rpm: 500.0,
            to_rpm: 3000.0,
            duration_s: 2.0,
            settle_s: 0.2,
            orders: 3,
        }
    }
}

/// The amplitude of one mesh harmonic in one mesh force against speed.
#[derive(Debug, Clone, Serialize)]
pub struct OrderTrack {
    /// Position in the train (1-based) of the mesh whose force is analysed.
    pub signal_stage: usize,
    /// Name of that mesh.
    pub signal: String,
    /// Position in the train (1-based) of the mesh whose frequency the harmonic belongs to.
    pub mesh_stage: usize,
    /// Name of that mesh.
    pub mesh: String,
    /// Its mesh-frequency line as in the spectra ("f_m1", "f_m(NAME)").
    pub line: String,
    /// Harmonic number k of k f_m.
    pub harmonic: usize,
    /// Amplitude per frame (N).
    pub amplitude_n: Vec<f64>,
    /// Largest amplitude over the run-up (N).
    pub peak_amplitude_n: f64,
    /// Input speed at the largest amplitude (rpm).
    pub peak_rpm: f64,
    /// Frequency of the harmonic there (Hz).
    pub peak_frequency_hz: f64,
    /// Natural frequency nearest to it (Hz).
    pub nearest_natural_frequency_hz: f64,
}

impl OrderTrack {
    /// "k f_m1", "k f_m(NAME)" as in the spectra.
    pub fn name(&self) -> String {
        if self.harmonic == 1 {
            self.line.clone()
        } else {
            format!("{} {}", self.harmonic, self.line)
        }
    }
}

/// Result of a run-up.
#[derive(Debug, Clone, Serialize)]
pub struct RunupResult {
    /// Start speed (rpm).
    pub from_rpm: f64,
    /// End speed (rpm).
    pub to_rpm: f64,
    /// Ramp duration (s).
    pub duration_s: f64,
    /// Settling time before the ramp (s).
    pub settle_s: f64,
    /// Newmark time step (s).
    pub time_step_s: f64,
    /// Output torque (N m).
    pub output_torque_n_m: f64,
    /// Length of each analysis frame (s).
    pub frame_s: f64,
    /// Frequency resolution of the short-time spectra (Hz).
    pub resolution_hz: f64,
    /// Mean input speed of each frame (rpm).
    pub frame_rpm: Vec<f64>,
    /// Mesh names, in the train's order.
    pub meshes: Vec<String>,
    /// Mesh-frequency line names of the meshes ("f_m1", "f_m(NAME)").
    pub mesh_lines: Vec<String>,
    /// Mesh cycles per input revolution of each mesh (-).
    pub cycles_per_rev: Vec<f64>,
    /// The mesh orders: per mesh its name, line and cycles per input revolution.
    pub mesh_orders: Vec<crate::studies::sweep::MeshOrder>,
    /// The Campbell lines: every tracked harmonic of every mesh's frequency at each frame's
    /// mean speed.
    pub campbell_lines: Vec<crate::studies::sweep::CampbellLine>,
    /// Natural frequencies up to the analysed band (Hz).
    pub natural_frequencies_hz: Vec<f64>,
    /// Largest mesh force of each mesh during the ramp (N).
    pub max_mesh_force_n: Vec<f64>,
    /// Smallest mesh force of each mesh during the ramp (N); negative = contact lost.
    pub min_mesh_force_n: Vec<f64>,
    /// Share of the ramp's steps each mesh spent without drive-flank contact (teeth apart,
    /// back flanks, or a negative force of the linear contact model) (-).
    pub contact_loss_fraction: Vec<f64>,
    /// Input speed at the first such step of each mesh (rpm), if any.
    pub first_contact_loss_rpm: Vec<Option<f64>>,
    /// Order tracks: for each analysed mesh, the harmonics of every mesh in the train's order.
    pub tracks: Vec<OrderTrack>,
    /// Upper frequency of the waterfall (Hz).
    pub f_max_hz: f64,
    /// Frequencies of the waterfall rows (Hz).
    #[serde(skip)]
    pub waterfall_hz: Vec<f64>,
    /// Waterfall level per mesh, frame and row (dB re 1 N).
    #[serde(skip)]
    pub waterfall_db: Vec<Vec<Vec<f64>>>,
}

/// Rows of the waterfall (frequency cells; each the largest bin inside it).
const ROWS: usize = 240;

fn check(name: &str, v: f64, ok: bool, rule: &str) -> Result<()> {
    if ok && v.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(name, v, rule))
    }
}

/// Amplitude of the component of `x` at `order` cycles per revolution of the angle `angle`
/// (rad): 2 |sum w_i (x_i - mean) exp(-i order angle_i)| / sum w_i, with the
/// window `w` (same length).
pub fn order_amplitude(x: &[f64], angle: &[f64], w: &[f64], order: f64) -> f64 {
    let n = x.len().min(angle.len()).min(w.len());
    if n == 0 {
        return 0.0;
    }
    let mean = x[..n].iter().sum::<f64>() / n as f64;
    let (mut re, mut im, mut gain) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let ph = order * angle[i];
        let v = w[i] * (x[i] - mean);
        re += v * ph.cos();
        im -= v * ph.sin();
        gain += w[i];
    }
    if gain > 0.0 {
        2.0 * re.hypot(im) / gain
    } else {
        0.0
    }
}

/// Runs the ramp on `base` (speed drive) and analyses the force of every mesh.
pub fn runup(
    base: &Config,
    o: &RunupOptions,
    progress: Option<&dyn Fn(f64)>,
) -> Result<RunupResult> {
    crate::studies::sweep::check_sweep_speed("--from", o.from_rpm)?;
    crate::studies::sweep::check_sweep_speed("--to", o.to_rpm)?;
    if o.to_rpm == o.from_rpm {
        return Err(Error::invalid(
            "--to",
            o.to_rpm,
            "must differ from --from (a run-up ramps the speed up; --to below --from ramps it down)",
        ));
    }
    check(
        "--duration",
        o.duration_s,
        o.duration_s > 0.0 && o.duration_s <= 60.0,
        "ramp duration (s): must be finite, > 0 and <= 60",
    )?;
    if base.simulation.drive != Drive::Speed {
        return Err(Error::invalid(
            "simulation.drive",
            "torque",
            "the run-up prescribes the input speed: use drive = \"speed\"",
        ));
    }
    let mut cfg = base.clone();
    cfg.resolve_time_step(o.from_rpm.abs().max(o.to_rpm.abs()));
    cfg.load.input_speed_rpm = o.from_rpm;
    let gb = Gearbox::new(&cfg)?;
    runup_on(&gb, o, progress)
}

/// The run-up of [`runup`] on the built gearbox `gb` (any train; its configuration gives the
/// time step, which must resolve the top speed, the output torque and the start speed).
pub fn runup_on(
    gb: &Gearbox,
    o: &RunupOptions,
    progress: Option<&dyn Fn(f64)>,
) -> Result<RunupResult> {
    let cfg = &gb.config;
    let modes = gb.modes()?;
    let nm = gb.train.meshes.len();
    if (cfg.load.input_speed_rpm - o.from_rpm).abs() > 1e-9 * o.from_rpm.abs() {
        return Err(Error::invalid(
            "load.input_speed_rpm",
            cfg.load.input_speed_rpm,
            format!(
                "the run-up starts at the configured input speed: must equal --from = {} rpm",
                o.from_rpm
            ),
        ));
    }
    let mut sim = Simulation::new(gb)?;
    let dt = sim.time_step();
    let rad = |rpm: f64| rpm * PI / 30.0;
    let settle = (o.settle_s / dt).round() as usize;
    let n = (o.duration_s / dt).round().max(2.0) as usize;
    for k in 0..settle {
        sim.step()?;
        if let Some(p) = progress {
            if k % 1000 == 0 {
                p(0.1 * k as f64 / settle.max(1) as f64);
            }
        }
    }
    let mut force: Vec<Vec<f64>> = (0..nm).map(|_| Vec::with_capacity(n)).collect();
    let mut angle = Vec::with_capacity(n);
    let mut rpm = Vec::with_capacity(n);
    let a0 = sim.outputs().shaft_angle_rad[0];
    let mut lost = vec![0usize; nm];
    let mut first_lost: Vec<Option<f64>> = vec![None; nm];
    for k in 0..n {
        // speed at the middle of the step, so the angle follows the ramp exactly
        let s = o.from_rpm + (o.to_rpm - o.from_rpm) * (k as f64 + 0.5) / n as f64;
        sim.set_input_speed(rad(s));
        sim.step()?;
        let out = sim.outputs();
        for (f, x) in force.iter_mut().zip(&out.mesh_force_n) {
            f.push(*x);
        }
        angle.push(out.shaft_angle_rad[0] - a0);
        for i in 0..nm {
            if out.contact_state[i] != ContactState::Drive || out.mesh_force_n[i] < 0.0 {
                lost[i] += 1;
                first_lost[i].get_or_insert(s);
            }
        }
        rpm.push(o.from_rpm + (o.to_rpm - o.from_rpm) * (k + 1) as f64 / n as f64);
        if let Some(p) = progress {
            if k % 1000 == 0 {
                p(0.1 + 0.9 * k as f64 / n as f64);
            }
        }
    }
    let cpr = gb.mesh_cycles_per_input_rev();
    let lines: Vec<String> = (0..nm)
        .map(|i| super::spectra::mesh_line_name(gb, i))
        .collect();
    let top_rpm = o.from_rpm.max(o.to_rpm);
    let fastest = cpr.iter().copied().fold(0.0, f64::max);
    let slowest = cpr.iter().copied().fold(f64::INFINITY, f64::min);
    let f_max = (1.15 * o.orders.max(1) as f64 * fastest * top_rpm / 60.0).min(0.5 / dt);
    // frames: about 60 over the ramp, at least 4 cycles of the slowest mesh at the lower speed
    let low_rpm = o.from_rpm.min(o.to_rpm);
    let frame_s = (o.duration_s / 30.0)
        .max(4.0 * 60.0 / (slowest * low_rpm))
        .min(o.duration_s);
    let len = ((frame_s / dt).round() as usize).clamp(2, n);
    let hop = (len / 2).max(1);
    let starts: Vec<usize> = (0..=(n - len) / hop).map(|i| i * hop).collect();
    let w: Vec<f64> = (0..len)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / len as f64).cos())
        .collect();
    let frame_rpm: Vec<f64> = starts
        .iter()
        .map(|&s| rpm[s..s + len].iter().sum::<f64>() / len as f64)
        .collect();
    let mut tracks = Vec::new();
    let nat: Vec<f64> = modes
        .modes
        .iter()
        .map(|m| m.frequency_hz)
        .filter(|f| *f <= f_max)
        .collect();
    let nearest = |f: f64| {
        modes
            .modes
            .iter()
            .map(|m| m.frequency_hz)
            .min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs()))
            .unwrap_or(f64::NAN)
    };
    for (sig, x) in force.iter().enumerate() {
        for (ms, c) in cpr.iter().enumerate() {
            for k in 1..=o.orders {
                let amp: Vec<f64> = starts
                    .iter()
                    .map(|&s| order_amplitude(&x[s..s + len], &angle[s..s + len], &w, k as f64 * c))
                    .collect();
                let (i_pk, a_pk) = amp
                    .iter()
                    .copied()
                    .enumerate()
                    .fold((0, f64::MIN), |b, (i, a)| if a > b.1 { (i, a) } else { b });
                let f_pk = k as f64 * c * frame_rpm[i_pk] / 60.0;
                tracks.push(OrderTrack {
                    signal_stage: sig + 1,
                    signal: gb.train.meshes[sig].name.clone(),
                    mesh_stage: ms + 1,
                    mesh: gb.train.meshes[ms].name.clone(),
                    line: lines[ms].clone(),
                    harmonic: k,
                    amplitude_n: amp,
                    peak_amplitude_n: a_pk,
                    peak_rpm: frame_rpm[i_pk],
                    peak_frequency_hz: f_pk,
                    nearest_natural_frequency_hz: nearest(f_pk),
                });
            }
        }
    }
    // waterfall: short-time amplitude spectra, each row the largest bin inside it
    let rows: Vec<f64> = (0..ROWS)
        .map(|j| (j as f64 + 0.5) * f_max / ROWS as f64)
        .collect();
    let mut waterfall: Vec<Vec<Vec<f64>>> = vec![Vec::new(); nm];
    let mut resolution = 0.0;
    for (sig, x) in force.iter().enumerate() {
        for &s in &starts {
            let sp = spectrum::amplitude_spectrum(&x[s..s + len], dt);
            resolution = sp.resolution_hz;
            let mut col = vec![f64::MIN; ROWS];
            for (f, a) in sp.frequency_hz.iter().zip(&sp.amplitude) {
                let j = (f / f_max * ROWS as f64) as usize;
                if j < ROWS && *f > 0.0 {
                    col[j] = col[j].max(20.0 * a.max(1e-12).log10());
                }
            }
            // rows narrower than a bin take their neighbour's value
            for j in 1..ROWS {
                if col[j] == f64::MIN {
                    col[j] = col[j - 1];
                }
            }
            if col[0] == f64::MIN {
                col[0] = col
                    .iter()
                    .copied()
                    .find(|v| *v > f64::MIN)
                    .unwrap_or(-240.0);
            }
            waterfall[sig].push(col);
        }
    }
    let stat = |i: usize, f: fn(f64, f64) -> f64, init: f64| force[i].iter().copied().fold(init, f);
    let names: Vec<String> = gb.train.meshes.iter().map(|m| m.name.clone()).collect();
    let orders = crate::studies::sweep::mesh_orders(&names, &cpr);
    let campbell = crate::studies::sweep::campbell_lines(&orders, o.orders, &frame_rpm);
    Ok(RunupResult {
        from_rpm: o.from_rpm,
        to_rpm: o.to_rpm,
        duration_s: o.duration_s,
        settle_s: settle as f64 * dt,
        time_step_s: dt,
        output_torque_n_m: cfg.load.output_torque_n_m,
        frame_s: len as f64 * dt,
        resolution_hz: resolution,
        frame_rpm,
        meshes: names,
        mesh_lines: lines,
        mesh_orders: orders,
        campbell_lines: campbell,
        cycles_per_rev: cpr,
        natural_frequencies_hz: nat,
        max_mesh_force_n: (0..nm).map(|i| stat(i, f64::max, f64::MIN)).collect(),
        min_mesh_force_n: (0..nm).map(|i| stat(i, f64::min, f64::MAX)).collect(),
        contact_loss_fraction: lost.iter().map(|&l| l as f64 / n as f64).collect(),
        first_contact_loss_rpm: first_lost,
        tracks,
        f_max_hz: f_max,
        waterfall_hz: rows,
        waterfall_db: waterfall,
    })
}

/// The printed table: run settings, then per order track its peak (units in every column).
pub fn table(r: &RunupResult) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# run-up {:.0} -> {:.0} rpm in {} s (speed drive, linear ramp, after {:.2} s at {:.0} rpm), output torque {} N m, dt {} s",
        r.from_rpm, r.to_rpm, r.duration_s, r.settle_s, r.from_rpm, r.output_torque_n_m, r.time_step_s
    );
    let _ = writeln!(
        s,
        "# {} frames of {:.4} s (half overlapping, Hann), spectra to {:.0} Hz at {:.2} Hz resolution; order tracking by the mesh phase",
        r.frame_rpm.len(),
        r.frame_s,
        r.f_max_hz,
        r.resolution_hz
    );
    let _ = writeln!(
        s,
        "# mesh orders (mesh cycles per input revolution): {}",
        r.mesh_orders
            .iter()
            .map(|o| format!("{} {} = {:.4}", o.mesh, o.line, o.cycles_per_input_rev))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let loss = |i: usize| match r.first_contact_loss_rpm[i] {
        Some(n) => format!(
            "{:.2}% of the ramp, first at {n:.0} rpm",
            100.0 * r.contact_loss_fraction[i]
        ),
        None => "never".into(),
    };
    let range: Vec<String> = (0..r.meshes.len())
        .map(|i| {
            format!(
                "{} {:.1} .. {:.1} N",
                crate::report::mesh_label(&r.meshes[i]),
                r.min_mesh_force_n[i],
                r.max_mesh_force_n[i]
            )
        })
        .collect();
    let lost: Vec<String> = (0..r.meshes.len())
        .map(|i| format!("{} {}", crate::report::mesh_label(&r.meshes[i]), loss(i)))
        .collect();
    let _ = writeln!(
        s,
        "# mesh force during the ramp: {}; drive-flank contact lost: {}\n",
        range.join(", "),
        lost.join(", ")
    );
    let _ = writeln!(
        s,
        "{:<22} {:<14} {:>15} {:>14} {:>16} {:>22}",
        "signal",
        "line",
        "peak ampl. (N)",
        "at speed (rpm)",
        "frequency (Hz)",
        "nearest natural (Hz)"
    );
    for t in &r.tracks {
        let _ = writeln!(
            s,
            "{:<22} {:<14} {:>15.2} {:>14.0} {:>16.1} {:>22.1}",
            format!("{} mesh force", crate::report::mesh_label(&t.signal)),
            t.name(),
            t.peak_amplitude_n,
            t.peak_rpm,
            t.peak_frequency_hz,
            t.nearest_natural_frequency_hz
        );
    }
    s
}

/// Writes into `dir`, per mesh NAME of the train: `runup_waterfall_NAME` (colour map, the
/// harmonics of every mesh as lines), `runup_orders_NAME` (order tracks against speed), each
/// as SVG and PNG, and `runup_orders.csv`.
pub fn plots(r: &RunupResult, dir: &Path) -> Result<()> {
    let (lo, hi) = (r.from_rpm.min(r.to_rpm), r.from_rpm.max(r.to_rpm));
    for (sig, mesh) in r.meshes.iter().enumerate() {
        let z = &r.waterfall_db[sig];
        let top = z.iter().flatten().copied().fold(f64::MIN, f64::max);
        let mut lines = Vec::new();
        for (ms, c) in r.cycles_per_rev.iter().enumerate() {
            for k in 1..=r.tracks.iter().map(|t| t.harmonic).max().unwrap_or(1) {
                let f = |n: f64| k as f64 * c * n / 60.0;
                lines.push(Series {
                    name: if k == 1 {
                        r.mesh_lines[ms].clone()
                    } else {
                        format!("{k} {}", r.mesh_lines[ms])
                    },
                    points: (0..=40)
                        .map(|i| lo + (hi - lo) * i as f64 / 40.0)
                        .map(|n| (n, f(n)))
                        .collect(),
                    style: Style::Line,
                });
            }
        }
        ColourMap {
            title: format!(
                "{mesh} mesh force during the run-up {:.0} -> {:.0} rpm",
                r.from_rpm, r.to_rpm
            ),
            x_label: "input speed (rpm)".into(),
            y_label: "frequency (Hz)".into(),
            z_label: "amplitude (dB re 1 N)".into(),
            x: r.frame_rpm.clone(),
            y: r.waterfall_hz.clone(),
            z: z.clone(),
            z_min: top - 60.0,
            z_max: top,
            lines,
            h_markers: r
                .natural_frequencies_hz
                .iter()
                .enumerate()
                .map(|(i, f)| Marker {
                    label: format!("mode {} {:.0} Hz", i + 1, f),
                    x: *f,
                })
                .collect(),
            size: (1000, 620),
        }
        .write(&dir.join(format!("runup_waterfall_{mesh}.svg")))?;
        let mut c = Chart::new(
            &format!("{mesh} mesh force: mesh harmonics against speed (order tracking)"),
            "input speed (rpm)",
            "amplitude (N)",
        );
        for t in r.tracks.iter().filter(|t| t.signal_stage == sig + 1) {
            c = c.with(
                &t.name(),
                r.frame_rpm
                    .iter()
                    .copied()
                    .zip(t.amplitude_n.iter().copied())
                    .collect(),
            );
        }
        c.legend = Legend::UpperLeft;
        c.write(&dir.join(format!("runup_orders_{mesh}.svg")))?;
    }
    let mut csv = String::from("input_speed_rpm");
    for t in &r.tracks {
        let _ = write!(csv, ",{}_{}_n", t.signal, t.name().replace(' ', ""));
    }
    csv.push('\n');
    for (i, n) in r.frame_rpm.iter().enumerate() {
        let _ = write!(csv, "{n:.3}");
        for t in &r.tracks {
            let _ = write!(csv, ",{:.6}", t.amplitude_n[i]);
        }
        csv.push('\n');
    }
    crate::report::write_atomic(&dir.join("runup_orders.csv"), &csv)
}

#[cfg(test)]
mod tests {
    use super::order_amplitude;
    use std::f64::consts::PI;

    #[test]
    fn order_tracking_follows_a_harmonic_through_a_fast_ramp() {
        // input speed 500 -> 3000 rpm in 0.1 s; 36 cycles per revolution, 7 N, plus a
        // 20 N component at 11.6 cycles per revolution that must not leak into order 36
        let dt = 1e-5;
        let n = 10_000;
        let w0 = 500.0 * PI / 30.0;
        let a = (3000.0 - 500.0) * PI / 30.0 / 0.1;
        let angle: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                w0 * t + 0.5 * a * t * t
            })
            .collect();
        let x: Vec<f64> = angle
            .iter()
            .map(|p| 100.0 + 7.0 * (36.0 * p + 0.3).cos() + 20.0 * (11.6 * p).sin())
            .collect();
        let w: Vec<f64> = (0..n)
            .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos())
            .collect();
        let a36 = order_amplitude(&x, &angle, &w, 36.0);
        let a12 = order_amplitude(&x, &angle, &w, 11.6);
        let a72 = order_amplitude(&x, &angle, &w, 72.0);
        assert!((a36 - 7.0).abs() < 0.05, "{a36}");
        assert!((a12 - 20.0).abs() < 0.15, "{a12}");
        assert!(a72 < 0.05, "{a72}");
    }
}
