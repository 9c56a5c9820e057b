//! Detection of a response that grows without bound: the one check that every run (CLI,
//! sweeps, studies, FMU) goes through, step by step, inside the simulation.
//!
//! Criterion, per stage: the largest |mesh force| in consecutive windows of
//! [`WINDOW_S`] seconds. The response is unbounded when the last [`GROWING_WINDOWS`]
//! window maxima each exceed the one before by more than [`GROWTH_FACTOR`] and the latest
//! exceeds [`ALARM_MULTIPLE`] times the stage's static mesh force (at least
//! [`FORCE_FLOOR_N`]), or at once when one force exceeds [`ABSURD_MULTIPLE`] times that
//! scale (no gear tooth carries that). The linear mesh model does this inside its zones of
//! parametric instability; teeth that can separate stay bounded there.

/// Length of one observation window (s).
pub const WINDOW_S: f64 = 0.01;
/// Consecutive growing windows that make an unbounded response.
pub const GROWING_WINDOWS: usize = 4;
/// Growth from one window maximum to the next that counts as growing (-).
pub const GROWTH_FACTOR: f64 = 1.3;
/// The latest window maximum must exceed this many static forces (-).
pub const ALARM_MULTIPLE: f64 = 10.0;
/// A single force beyond this many static forces stops the run at once (-).
pub const ABSURD_MULTIPLE: f64 = 1000.0;
/// Smallest force scale (N), for runs at no load.
pub const FORCE_FLOOR_N: f64 = 100.0;

/// What the monitor saw when it raised the alarm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GrowthAlarm {
    /// Stage index (0 or 1).
    pub stage: usize,
    /// Time of the alarm (s).
    pub time_s: f64,
    /// The window maxima that grew, oldest first (N), or the single absurd force.
    pub maxima_n: [f64; GROWING_WINDOWS + 1],
    /// The force scale of the stage (N).
    pub scale_n: f64,
}

/// Window maxima of |mesh force| per mesh; no allocation after [`GrowthMonitor::new`].
#[derive(Debug, Clone, PartialEq)]
pub struct GrowthMonitor {
    scale: Vec<f64>,
    window_start: f64,
    current: Vec<f64>,
    /// last closed window maxima per mesh, oldest first
    history: Vec<[f64; GROWING_WINDOWS + 1]>,
    closed: usize,
}

impl GrowthMonitor {
    /// With the static mesh force of each mesh (N).
    pub fn new(static_force_n: &[f64]) -> GrowthMonitor {
        GrowthMonitor {
            scale: static_force_n
                .iter()
                .map(|f| f.abs().max(FORCE_FLOOR_N))
                .collect(),
            window_start: 0.0,
            current: vec![0.0; static_force_n.len()],
            history: vec![[0.0; GROWING_WINDOWS + 1]; static_force_n.len()],
            closed: 0,
        }
    }

    /// Starts afresh at time `t` (s) (after a restored state or a reset).
    pub fn restart(&mut self, t: f64) {
        self.window_start = t;
        self.current.fill(0.0);
        self.history.fill([0.0; GROWING_WINDOWS + 1]);
        self.closed = 0;
    }

    /// Length of [`Self::to_floats`]: window start, one current maximum per mesh, the count
    /// of closed windows, the history of each mesh.
    pub fn floats(&self) -> usize {
        2 + self.current.len() * (GROWING_WINDOWS + 2)
    }

    /// The monitor's state as floats (for saved simulation states).
    pub fn to_floats(&self) -> Vec<f64> {
        let mut x = Vec::with_capacity(self.floats());
        x.push(self.window_start);
        x.extend_from_slice(&self.current);
        x.push(self.closed as f64);
        for h in &self.history {
            x.extend_from_slice(h);
        }
        x
    }

    /// Restores [`Self::to_floats`]; checks before it changes anything.
    pub fn set_floats(&mut self, x: &[f64]) -> Result<(), String> {
        if x.len() != self.floats() {
            return Err(format!(
                "growth monitor: {} values, expected {}",
                x.len(),
                self.floats()
            ));
        }
        let nm = self.current.len();
        if !(x[1 + nm] >= 0.0 && x[1 + nm].fract() == 0.0) || x[1..].iter().any(|v| !(*v >= 0.0)) {
            return Err("growth monitor: negative or fractional value".into());
        }
        self.window_start = x[0];
        self.current.copy_from_slice(&x[1..1 + nm]);
        self.closed = x[1 + nm] as usize;
        for (i, h) in self.history.iter_mut().enumerate() {
            let at = 2 + nm + i * (GROWING_WINDOWS + 1);
            h.copy_from_slice(&x[at..at + GROWING_WINDOWS + 1]);
        }
        Ok(())
    }

    /// Adds the mesh forces (N) at time `t` (s), one per mesh.
    #[inline]
    pub fn observe(&mut self, t: f64, forces_n: &[f64]) -> Option<GrowthAlarm> {
        let n = forces_n.len();
        let (current, scale) = (&mut self.current[..n], &self.scale[..n]);
        for (i, f) in forces_n.iter().enumerate() {
            let a = f.abs();
            if a > current[i] || a.is_nan() {
                current[i] = a;
            }
            if !(a <= ABSURD_MULTIPLE * scale[i]) {
                let mut maxima = [0.0; GROWING_WINDOWS + 1];
                maxima[GROWING_WINDOWS] = a;
                return Some(GrowthAlarm {
                    stage: i,
                    time_s: t,
                    maxima_n: maxima,
                    scale_n: self.scale[i],
                });
            }
        }
        if t - self.window_start < WINDOW_S {
            return None;
        }
        self.window_start = t;
        self.closed += 1;
        let mut alarm = None;
        for i in 0..self.history.len() {
            let h = &mut self.history[i];
            h.copy_within(1.., 0);
            h[GROWING_WINDOWS] = self.current[i];
            self.current[i] = 0.0;
            let growing = h.windows(2).all(|w| w[1] > GROWTH_FACTOR * w[0]);
            if alarm.is_none()
                && self.closed > GROWING_WINDOWS
                && growing
                && h[GROWING_WINDOWS] > ALARM_MULTIPLE * self.scale[i]
            {
                alarm = Some(GrowthAlarm {
                    stage: i,
                    time_s: t,
                    maxima_n: *h,
                    scale_n: self.scale[i],
                });
            }
        }
        alarm
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponential_growth_alarms_and_a_bounded_response_does_not() {
        // 500 N static, response 20 % above it, growing e^(60 t) from 1 N
        let mut m = GrowthMonitor::new(&[500.0, 1500.0]);
        let mut alarm = None;
        for k in 0..100_000 {
            let t = k as f64 * 1e-5;
            let f = 500.0 + (60.0 * t).exp() * (6000.0 * t).sin();
            if let Some(a) = m.observe(t, &[f, 1500.0]) {
                alarm = Some(a);
                break;
            }
        }
        let a = alarm.expect("unbounded growth detected");
        assert_eq!(a.stage, 0);
        // alarm once the window maximum passes 10 x 500 N: e^(60 t) ~ 4500 -> t ~ 0.14 s
        assert!(a.time_s > 0.1 && a.time_s < 0.2, "{a:?}");
        let mut m = GrowthMonitor::new(&[500.0, 1500.0]);
        for k in 0..200_000 {
            let t = k as f64 * 1e-5;
            // a resonance at 4 x static that builds up and saturates
            let f = 500.0 + 2000.0 * (1.0 - (-30.0 * t).exp()) * (6000.0 * t).sin();
            assert!(m.observe(t, &[f, 0.0]).is_none(), "false alarm at {t}");
        }
        // one absurd force stops at once
        let mut m = GrowthMonitor::new(&[500.0, 1500.0]);
        assert!(m.observe(0.0, &[1e9, 0.0]).is_some());
    }
}
