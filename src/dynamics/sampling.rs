//! Time resolution rules of a run: the internal Newmark step against the mesh harmonics the
//! model contains, and a recording or communication interval against the mesh frequency.
//!
//! - Internal step: at least [`MIN_STEPS_PER_MESH_PERIOD`] steps per period of the highest
//!   mesh harmonic of the excitation at the run's highest input speed. The harmonics are the
//!   transmission-error harmonics 1..n of each stage (the highest one with a non-zero
//!   amplitude, at least the first): a step of 1e-5 s gives 333 steps per stage-1 mesh period
//!   at 500 rpm and meets the rule up to 8333 rpm.
//! - Automatic step (`simulation.time_step_s = 0`, the default of the library and the CLI): 5e-6 s
//!   with the input end held in torsion, 2.5e-6 s with any other boundary, halved until mesh
//!   harmonic 4 of the faster stage has 30 steps per period ([`crate::config::auto_time_step`]).
//! - Sampling: a sampled history (communication points of the FMU, rows of a recorded
//!   table) aliases the mesh force as soon as its interval exceeds half the period of a mesh
//!   harmonic that the internal step resolves (by the rule above: up to 1 / (20 dt), 5 kHz at
//!   the default step); its mean and maximum are then those of the samples, not of the
//!   signal. At 500 rpm the 5e-6 s step (the automatic one there with the input end held, and the
//!   FMU's default)
//!   resolves harmonic 103 of stage 2 (9.96 kHz), so intervals above 0.050 ms alias; a
//!   1e-5 s step resolves harmonic 51 (4.93 kHz), intervals above 0.101 ms alias.

use crate::error::{Error, Result};
use crate::gearbox::Gearbox;

/// Fewest internal steps per period of the highest mesh harmonic (-).
pub const MIN_STEPS_PER_MESH_PERIOD: f64 = 20.0;

/// The mesh harmonics of a gearbox as rates per input revolution (so that a running FMU
/// can ask at any input speed without the gearbox).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshHarmonics {
    /// Mesh cycles per input revolution, per mesh (-).
    cycles_per_rev: Vec<f64>,
    /// Highest transmission-error harmonic with a non-zero amplitude per mesh (>= 1).
    orders: Vec<usize>,
    /// Mesh names, for messages.
    names: Vec<String>,
}

impl MeshHarmonics {
    /// The harmonics of `gb`.
    pub fn of(gb: &Gearbox) -> MeshHarmonics {
        let order = |st: &crate::config::StageConfig| {
            st.te_amplitudes_m
                .iter()
                .rposition(|a| *a != 0.0)
                .map_or(1, |k| k + 1)
        };
        let meshes = &gb.train.meshes;
        MeshHarmonics {
            cycles_per_rev: meshes.iter().map(|m| m.cycles_per_input_rev).collect(),
            orders: meshes.iter().map(|m| order(&m.settings)).collect(),
            names: meshes.iter().map(|m| m.name.clone()).collect(),
        }
    }

    /// "mesh harmonic K of stage N" / "... of mesh NAME", "the stage-N mesh frequency" /
    /// "the mesh frequency of mesh NAME" for harmonic 1 of the mesh at position `stage`
    /// (1-based).
    fn harmonic_words(&self, stage: usize, order: usize) -> String {
        let name = self
            .names
            .get(stage - 1)
            .cloned()
            .unwrap_or_else(|| format!("stage{stage}"));
        let w = crate::report::mesh_words(&name);
        match (order, w.strip_prefix("stage ")) {
            (1, Some(n)) => format!("the stage-{n} mesh frequency"),
            (1, None) => format!("the mesh frequency of {w}"),
            _ => format!("mesh harmonic {order} of {w}"),
        }
    }

    /// Highest mesh harmonic of the excitation at input speed `rpm`: (frequency in Hz,
    /// stage 1-based, harmonic order).
    pub fn highest(&self, rpm: f64) -> (f64, usize, usize) {
        let mut best = (0.0, 1, 1);
        for i in 0..self.orders.len() {
            let f = self.orders[i] as f64 * self.cycles_per_rev[i] * rpm.abs() / 60.0;
            if f > best.0 {
                best = (f, i + 1, self.orders[i]);
            }
        }
        best
    }

    /// Highest mesh fundamental at `rpm` (Hz) and its mesh (1-based; the first of equals).
    pub fn fundamental(&self, rpm: f64) -> (f64, usize) {
        let mut best = (0.0, 1);
        for (i, c) in self.cycles_per_rev.iter().enumerate() {
            let f = c * rpm.abs() / 60.0;
            if i == 0 || f > best.0 {
                best = (f, i + 1);
            }
        }
        best
    }

    /// The same gearbox with other transmission-error harmonics (a change between steps).
    pub fn with_transmission_error(
        &self,
        te: &[crate::excitation::TransmissionError],
    ) -> MeshHarmonics {
        let order = |t: &crate::excitation::TransmissionError| {
            t.amplitudes()
                .iter()
                .rposition(|a| *a != 0.0)
                .map_or(1, |k| k + 1)
        };
        MeshHarmonics {
            cycles_per_rev: self.cycles_per_rev.clone(),
            orders: te.iter().map(order).collect(),
            names: self.names.clone(),
        }
    }

    /// Refuses an internal step `dt` (s) that gives fewer than
    /// [`MIN_STEPS_PER_MESH_PERIOD`] steps per period of the highest mesh harmonic at the
    /// run's highest input speed `max_rpm`; the error names `simulation.time_step_s`.
    pub fn check_time_step(&self, dt: f64, max_rpm: f64) -> Result<()> {
        let (f, stage, order) = self.highest(max_rpm);
        if f <= 0.0 {
            return Ok(());
        }
        let steps = 1.0 / (f * dt);
        if steps < MIN_STEPS_PER_MESH_PERIOD {
            let harmonic = self.harmonic_words(stage, order);
            return Err(Error::invalid(
                "simulation.time_step_s",
                dt,
                format!(
                    "must give at least {MIN_STEPS_PER_MESH_PERIOD} steps per period of the highest mesh harmonic: {harmonic} is {f:.1} Hz at {:.1} rpm, {steps:.2} steps per period; use at most {:.3e} s",
                    max_rpm.abs(),
                    1.0 / (MIN_STEPS_PER_MESH_PERIOD * f)
                ),
            ));
        }
        Ok(())
    }

    /// Highest mesh harmonic that an internal step `dt` (s) resolves with at least
    /// [`MIN_STEPS_PER_MESH_PERIOD`] steps per period at input speed `rpm`: (frequency in
    /// Hz, stage 1-based, harmonic order), or None when not even the fundamental is.
    pub fn highest_resolved(&self, rpm: f64, dt: f64) -> Option<(f64, usize, usize)> {
        let limit = 1.0 / (MIN_STEPS_PER_MESH_PERIOD * dt);
        let mut best: Option<(f64, usize, usize)> = None;
        for i in 0..self.cycles_per_rev.len() {
            let f = self.cycles_per_rev[i] * rpm.abs() / 60.0;
            if f <= 0.0 || f > limit * (1.0 + 1e-12) {
                continue;
            }
            let k = ((limit / f) * (1.0 + 1e-12)).floor().max(1.0);
            if best.is_none_or(|(b, _, _)| k * f > b) {
                best = Some((k * f, i + 1, k as usize));
            }
        }
        best
    }

    /// The sampling warning for an interval `interval_s` (s) of a run with internal step
    /// `dt` (s) at input speed `rpm`, or None: the samples alias the mesh force as soon as
    /// the interval is longer than half the period of a mesh harmonic that the internal
    /// step resolves ([`Self::highest_resolved`]). `what` names the interval ("the
    /// communication step", "--hold"), `instead` what to use instead.
    pub fn aliasing_warning(
        &self,
        rpm: f64,
        dt: f64,
        interval_s: f64,
        what: &str,
        instead: &str,
    ) -> Option<String> {
        let (f, stage, order) = self.highest_resolved(rpm, dt)?;
        if interval_s <= 0.5 / f * (1.0 + 1e-9) {
            return None;
        }
        let mesh = crate::report::mesh_words(
            &self
                .names
                .get(stage - 1)
                .cloned()
                .unwrap_or_else(|| format!("stage{stage}")),
        );
        Some(format!(
            "{what} {interval_s} s is longer than half the period of mesh harmonic {order} of {mesh} ({f:.1} Hz at {:.1} rpm, half period {:.3e} s), the highest one the internal step of {dt} s resolves with {MIN_STEPS_PER_MESH_PERIOD} steps per period: the samples alias the mesh force, so their mean and maximum are not the signal's; {instead}",
            rpm.abs(),
            0.5 / f,
        ))
    }
}

/// [`MeshHarmonics::highest`] of `gb`.
pub fn highest_mesh_harmonic(gb: &Gearbox, rpm: f64) -> (f64, usize, usize) {
    MeshHarmonics::of(gb).highest(rpm)
}

/// [`MeshHarmonics::check_time_step`] of `gb` with its `simulation.time_step_s`.
pub fn check_time_step(gb: &Gearbox, max_rpm: f64) -> Result<()> {
    MeshHarmonics::of(gb).check_time_step(gb.config.simulation.time_step_s, max_rpm)
}

/// [`MeshHarmonics::aliasing_warning`] of `gb` with its `simulation.time_step_s`.
pub fn aliasing_warning(
    gb: &Gearbox,
    rpm: f64,
    interval_s: f64,
    what: &str,
    instead: &str,
) -> Option<String> {
    MeshHarmonics::of(gb).aliasing_warning(
        rpm,
        gb.config.simulation.time_step_s,
        interval_s,
        what,
        instead,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    #[test]
    fn fmu_default_step_meets_the_rule_up_to_8333_rpm() {
        let mut c = Config::default();
        c.simulation.time_step_s = 1e-5;
        let gb = Gearbox::new(&c).unwrap();
        let (f, stage, order) = highest_mesh_harmonic(&gb, 500.0);
        assert!((f - 300.0).abs() < 1e-9 && stage == 1 && order == 1, "{f}");
        check_time_step(&gb, 8000.0).unwrap();
        let e = check_time_step(&gb, 9000.0).unwrap_err().to_string();
        assert!(
            e.contains("simulation.time_step_s") && e.contains("5400.0 Hz"),
            "{e}"
        );
    }

    #[test]
    fn te_harmonics_raise_the_highest_harmonic() {
        let mut c = Config::default();
        c.mesh.stage2.te_amplitudes_m = vec![1e-6, 0.0, 0.0, 1e-6];
        c.mesh.stage2.te_phases_deg = vec![0.0; 4];
        let gb = Gearbox::new(&c).unwrap();
        let (f, stage, order) = highest_mesh_harmonic(&gb, 500.0);
        // stage 2: 29 teeth at 500 * 36 / 90 rpm, fourth harmonic (above stage 1's 300 Hz)
        assert_eq!((stage, order), (2, 4));
        assert!((f - 4.0 * 29.0 * 200.0 / 60.0).abs() < 1e-9, "{f}");
    }

    #[test]
    fn warning_beyond_half_the_period_of_the_highest_resolved_harmonic() {
        let mut c = Config::default();
        c.simulation.time_step_s = 1e-5;
        let gb = Gearbox::new(&c).unwrap();
        // dt 1e-5 s resolves up to 5 kHz: harmonic 51 of stage 2's 96.67 Hz (4930 Hz) is
        // above harmonic 16 of stage 1's 300 Hz (4800 Hz)
        let h = MeshHarmonics::of(&gb);
        let (f, stage, order) = h.highest_resolved(500.0, 1e-5).unwrap();
        assert_eq!((stage, order), (2, 51));
        assert!((f - 51.0 * 29.0 * 200.0 / 60.0).abs() < 1e-9, "{f}");
        assert!(aliasing_warning(&gb, 500.0, 1.0e-4, "step", "x").is_none());
        let w = aliasing_warning(&gb, 500.0, 1.0e-3, "step", "use y").unwrap();
        assert!(
            w.contains("mesh harmonic 51 of stage 2") && w.ends_with("use y"),
            "{w}"
        );
        assert!(aliasing_warning(&gb, 0.0, 1.0, "step", "x").is_none());
    }

    /// A system file's meshes are named in the step check and the warning (the idler
    /// train: meshes "in" and "out", 25 cycles per input revolution each).
    #[test]
    fn messages_name_the_meshes_of_a_system_file() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("systems/idler.toml");
        let text = std::fs::read_to_string(&path).unwrap();
        let mut c = crate::fmu::system::parse(&text, "idler.toml")
            .unwrap()
            .config;
        c.simulation.time_step_s = 1e-5;
        let gb = Gearbox::new(&c).unwrap();
        let e = MeshHarmonics::of(&gb)
            .check_time_step(1e-3, 500.0)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("the mesh frequency of mesh in") && !e.contains("stage"),
            "{e}"
        );
        let w = aliasing_warning(&gb, 500.0, 1.0e-3, "step", "x").unwrap();
        assert!(w.contains("of mesh in (") && !w.contains("stage"), "{w}");
    }
}
