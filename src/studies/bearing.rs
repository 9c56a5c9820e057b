//! Bearing stiffness fluctuation on / off (seed Section 7.4): the same run with
//! k_a = `bearing.fluctuation_n_per_m` and with k_a = 0; the bearing spectra's ball-pass lines
//! f_b and sidebands k f_m +- f_b with and without, and the change of the maximum mesh force.

use super::spectra::{analyse, line_amplitude, named_lines, SpectrumAnalysis};
use super::Signal;
use crate::config::Config;
use crate::dynamics::{run, RunOptions};
use crate::error::Result;
use crate::gearbox::Gearbox;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

/// Amplitude of one named line with and without the fluctuation.
#[derive(Debug, Clone, Serialize)]
pub struct LineAmplitude {
    /// Bearing signal.
    pub signal: String,
    /// Line name.
    pub line: String,
    /// Line frequency (Hz).
    pub frequency_hz: f64,
    /// Amplitude with k_a (signal unit).
    pub with_ka: f64,
    /// Amplitude with k_a = 0.
    pub without_ka: f64,
}

/// The comparison.
#[derive(Debug, Clone, Serialize)]
pub struct BearingStudy {
    /// Configuration summary (with fluctuation).
    pub configuration: String,
    /// k_a used (N/m).
    pub k_a_n_per_m: f64,
    /// Input speed (rpm).
    pub rpm: f64,
    /// Max mesh force per stage with and without k_a (N).
    pub mesh_max_n: [[f64; 2]; 2],
    /// Relative change of the max mesh force per stage (with - without) / without (-).
    pub mesh_max_change: [f64; 2],
    /// RMS dynamic mesh force per stage with and without (N).
    pub mesh_dynamic_rms_n: [[f64; 2]; 2],
    /// Ball-pass lines and sidebands of each shaft's bearings.
    pub lines: Vec<LineAmplitude>,
    /// Spectra of the plotted signal [with, without].
    #[serde(skip)]
    pub spectra: Vec<SpectrumAnalysis>,
}

/// Runs `base` with and without the fluctuation; `signals` are the bearing outputs
/// analysed (the first is plotted).
pub fn study(
    base: &Config,
    signals_of: &dyn Fn(&Gearbox) -> Vec<Signal>,
    transient_s: f64,
    record_s: f64,
    f_max_hz: f64,
) -> Result<BearingStudy> {
    let ka = if base.bearing.fluctuation_n_per_m != 0.0 {
        base.bearing.fluctuation_n_per_m
    } else {
        3.7e7
    };
    let mk = |k: f64| -> Result<(Gearbox, crate::dynamics::RunResult)> {
        let mut c = base.clone();
        c.bearing.fluctuation_n_per_m = k;
        let gb = Gearbox::new(&c)?;
        super::paper_layout_file_only(&gb, "bearing stiffness variation", "")?;
        let r = run(
            &gb,
            &RunOptions {
                duration_s: transient_s + record_s,
                discard_s: transient_s,
                record_every: 1,
            },
            None,
        )?;
        Ok((gb, r))
    };
    let (a, b) = rayon::join(|| mk(ka), || mk(0.0));
    let ((gb, ra), (_, rb)) = (a?, b?);
    let rpm = base.load.input_speed_rpm;
    let lines = named_lines(&gb, rpm, f_max_hz);
    let mut out = Vec::new();
    let mut spectra = Vec::new();
    let signals = signals_of(&gb);
    for (i, sig) in signals.iter().enumerate() {
        let sa = analyse(&gb, &ra, *sig, 10, f_max_hz);
        let sb = analyse(&gb, &rb, *sig, 10, f_max_hz);
        let shaft = &gb.train.shafts[sig.shaft(&gb).unwrap_or(0)].name;
        let mut names = vec![format!("f_b({shaft})")];
        // the paper's layout (checked above): its two meshes
        let (m1, m2) = (
            super::spectra::mesh_line_name(&gb, 0),
            super::spectra::mesh_line_name(&gb, 1),
        );
        for m in [m1.clone(), m2, format!("2 {m1}")] {
            names.push(format!("{m} - f_b({shaft})"));
            names.push(format!("{m} + f_b({shaft})"));
        }
        for n in names {
            if let Some(l) = lines.iter().find(|l| l.name == n) {
                out.push(LineAmplitude {
                    signal: sig.label(&gb),
                    line: n.clone(),
                    frequency_hz: l.frequency_hz,
                    with_ka: line_amplitude(&sa, &lines, &n),
                    without_ka: line_amplitude(&sb, &lines, &n),
                });
            }
        }
        if i == 0 {
            spectra = vec![sa, sb];
        }
    }
    let mx = |r: &crate::dynamics::RunResult| {
        [r.stages[0].mesh_force_n.max, r.stages[1].mesh_force_n.max]
    };
    let dr = |r: &crate::dynamics::RunResult| {
        let f = |i: usize| {
            (r.stages[i].mesh_force_n.rms.powi(2) - r.stages[i].mesh_force_n.mean.powi(2))
                .max(0.0)
                .sqrt()
        };
        [f(0), f(1)]
    };
    let (ma, mb) = (mx(&ra), mx(&rb));
    Ok(BearingStudy {
        configuration: super::config_summary(base),
        k_a_n_per_m: ka,
        rpm,
        mesh_max_n: [ma, mb],
        mesh_max_change: [(ma[0] - mb[0]) / mb[0], (ma[1] - mb[1]) / mb[1]],
        mesh_dynamic_rms_n: [dr(&ra), dr(&rb)],
        lines: out,
        spectra,
    })
}

/// The radial (v) acceleration of the first bearing of each shaft, the default signals.
pub fn default_signals(gb: &Gearbox) -> Vec<Signal> {
    (0..gb.assembly.bearings.len())
        .step_by(2)
        .map(|b| Signal::BearingAcceleration(b, 0))
        .collect()
}

/// Tables.
pub fn table(s: &BearingStudy) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "# bearing stiffness fluctuation k_a = {:.3e} N/m vs 0 at {} rpm; {}\n",
        s.k_a_n_per_m, s.rpm, s.configuration
    );
    let _ = writeln!(
        o,
        "{:<8} {:>16} {:>16} {:>10} {:>16} {:>16}",
        "stage", "max with (N)", "max without (N)", "change %", "rms' with (N)", "rms' without (N)"
    );
    for i in 0..2 {
        let _ = writeln!(
            o,
            "{:<8} {:>16.2} {:>16.2} {:>10.3} {:>16.2} {:>16.2}",
            i + 1,
            s.mesh_max_n[0][i],
            s.mesh_max_n[1][i],
            100.0 * s.mesh_max_change[i],
            s.mesh_dynamic_rms_n[0][i],
            s.mesh_dynamic_rms_n[1][i]
        );
    }
    let _ = writeln!(
        o,
        "\n{:<42} {:<28} {:>10} {:>12} {:>12} {:>10}",
        "signal", "line", "f (Hz)", "with k_a", "k_a = 0", "ratio"
    );
    for l in &s.lines {
        let _ = writeln!(
            o,
            "{:<42} {:<28} {:>10.2} {:>12.4e} {:>12.4e} {:>10.1}",
            l.signal,
            l.line,
            l.frequency_hz,
            l.with_ka,
            l.without_ka,
            l.with_ka / l.without_ka.max(1e-300)
        );
    }
    o
}

/// Writes `bearing_spectrum.svg` (with and without) and a zoom around f_m1.
pub fn plots(s: &BearingStudy, dir: &Path) -> Result<()> {
    if s.spectra.len() == 2 {
        let title = format!(
            "{} spectrum, {} rpm, with and without k_a",
            s.spectra[0].signal, s.rpm
        );
        let full = super::spectra::chart(
            &title,
            &[("k_a on", &s.spectra[0]), ("k_a = 0", &s.spectra[1])],
        );
        full.write(&dir.join("bearing_spectrum.svg"))?;
        let mut db = full.in_db(1.0, &s.spectra[0].unit, 120.0);
        db.title = format!("{title}, in dB");
        db.write(&dir.join("bearing_spectrum_db.svg"))?;
        let fm = s.spectra[0].mesh_hz[0];
        let zoom = |a: &SpectrumAnalysis| {
            let mut z = a.clone();
            let keep: Vec<usize> = (0..z.spectrum.frequency_hz.len())
                .filter(|&i| (z.spectrum.frequency_hz[i] - fm).abs() <= 0.25 * fm)
                .collect();
            z.spectrum.frequency_hz = keep.iter().map(|&i| a.spectrum.frequency_hz[i]).collect();
            z.spectrum.amplitude = keep.iter().map(|&i| a.spectrum.amplitude[i]).collect();
            z
        };
        let (za, zb) = (zoom(&s.spectra[0]), zoom(&s.spectra[1]));
        let mut c = super::spectra::chart(
            &format!("{title}: around f_m1"),
            &[("k_a on", &za), ("k_a = 0", &zb)],
        );
        let fb = &s.spectra[0].ballpass_hz;
        c.markers.retain(|m| (m.x - fm).abs() <= 0.25 * fm);
        for (j, n) in s.spectra[0].shafts.iter().enumerate() {
            for sgn in [-1.0, 1.0] {
                let label = format!("f_m1 {} f_b({n})", if sgn < 0.0 { "-" } else { "+" });
                if !c.markers.iter().any(|m| m.label == label) {
                    c.markers.push(crate::plot::Marker {
                        label,
                        x: fm + sgn * fb[j],
                    });
                }
            }
        }
        c.write(&dir.join("bearing_spectrum_fm1.svg"))?;
        let mut db = c.in_db(1.0, &s.spectra[0].unit, 120.0);
        db.title = format!("{title}: around f_m1, in dB");
        db.write(&dir.join("bearing_spectrum_fm1_db.svg"))?;
    }
    Ok(())
}
