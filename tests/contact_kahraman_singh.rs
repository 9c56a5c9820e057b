//! The dimensionless gear pair with backlash of Kahraman & Singh (J. Sound Vib. 142(1), 1990):
//! `x'' + 2 zeta x' + f(x) = F_m + F_a cos(Omega t)`, f the backlash law with half backlash
//! b = 1 (unit mass, unit stiffness, damping acting at all times), solved two ways: exactly
//! (piecewise closed form, `gearbox::studies::gear_pair`) and by the library's contact code
//! path (banded Newmark stepper, average acceleration, through the contact state iteration),
//! and compared with the first-harmonic balance, the method of their paper.
//!
//! What is compared (the paper's figures themselves were not available to us; the
//! parameters are their dimensionless set as summarised in the literature: zeta = 0.05,
//! b = 1, mean force F_m = 0.1):
//! - the three regimes at Omega = 0.8: no impact, single-sided impacts (drive flank opens),
//!   double-sided impacts (the back flank is hit), as F_a grows;
//! - the frequency response at F_a = 0.02 swept up and down with continuation (the state
//!   carried from one Omega to the next, the forcing phase continuous): the softening jump
//!   up and jump down, between the two solvers (within one grid step) and against the
//!   turning points of the harmonic balance.

#[path = "support/pair_stepper.rs"]
mod pair_stepper;

use faer::Mat;
use gearbox::dynamics::contact::ContactState;
use gearbox::studies::gear_pair::*;
use pair_stepper::*;
use std::cell::Cell;
use std::f64::consts::PI;
use std::rc::Rc;

const ZETA: f64 = 0.05;
const F_MEAN: f64 = 0.1;
/// Steps per natural period 2 pi of the library's integration.
const STEPS_PER_PERIOD: f64 = 128.0;

/// The library's contact code path on the dimensionless pair, with the forcing frequency and
/// phase changeable between steps.
struct LibraryPair {
    s: PairStepper,
    /// (Omega, phase) of the forcing
    forcing: Rc<Cell<(f64, f64)>>,
}

impl LibraryPair {
    fn new(f_alt: f64, omega: f64) -> Self {
        let p = GearPair::kahraman_singh(ZETA, 1.0, F_MEAN, f_alt, omega);
        let forcing = Rc::new(Cell::new((omega, 0.0)));
        let fc = forcing.clone();
        let load: Load = Box::new(move |t, f| {
            let (w, ph) = fc.get();
            f[0] = F_MEAN + f_alt * (w * t + ph).cos();
        });
        let m = Mat::from_fn(1, 1, |_, _| 1.0);
        let c = Mat::from_fn(1, 1, |_, _| 2.0 * ZETA);
        // static equilibrium on the drive flank: x = b + F_m
        let x0 = 1.0 + F_MEAN;
        let s = PairStepper::new(
            m,
            c,
            vec![1.0],
            &p,
            load,
            2.0 * PI / STEPS_PER_PERIOD,
            &[x0],
            &[0.0],
            ContactState::Drive,
        );
        LibraryPair { s, forcing }
    }

    /// Changes the forcing frequency keeping its phase continuous at the current time.
    fn set_omega(&mut self, w: f64) {
        let t = self.s.time();
        let (w0, ph0) = self.forcing.get();
        let phase = (w0 * t + ph0).rem_euclid(2.0 * PI);
        self.forcing.set((w, phase - w * t));
    }
}

/// Sweep of the library's contact code path over `omegas` with continuation.
fn library_sweep(f_alt: f64, omegas: &[f64], o: SweepOptions) -> Vec<ResponseStats> {
    let mut lp = LibraryPair::new(f_alt, omegas[0]);
    let dt = 2.0 * PI / STEPS_PER_PERIOD;
    let mut out = Vec::new();
    let mut x = Vec::new();
    for &w in omegas {
        lp.set_omega(w);
        let period = 2.0 * PI / w;
        let settle = (o.settle_periods as f64 * period / dt).round() as usize;
        for _ in 0..settle {
            lp.s.step();
        }
        let measure = (o.measure_periods as f64 * period / dt).round() as usize;
        let (mut sep, mut back) = (0, 0);
        x.clear();
        for _ in 0..measure {
            let (from, _) = lp.s.step();
            let to = lp.s.state[0];
            if from == ContactState::Drive && to != ContactState::Drive {
                sep += 1;
            }
            if from != ContactState::Back && to == ContactState::Back {
                back += 1;
            }
            x.push(lp.s.x_v().0);
        }
        let periods = measure as f64 * dt / period;
        out.push(ResponseStats::from_samples(w, &x, periods, sep, back));
    }
    out
}

fn exact_sweep(f_alt: f64, omegas: &[f64], o: SweepOptions) -> Vec<ResponseStats> {
    let p = GearPair::kahraman_singh(ZETA, 1.0, F_MEAN, f_alt, omegas[0]);
    sweep(&p, omegas, o).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// At fixed Omega = 0.8, growing F_a takes the pair from no impact through single-sided
/// impacts (the drive flank opens once per period) to double-sided impacts (the back flank
/// is hit once per period); both solvers agree on the regime and on the peak-to-peak
/// response.
#[test]
fn three_regimes_at_fixed_frequency() {
    let o = SweepOptions {
        settle_periods: 150,
        measure_periods: 10,
        samples_per_period: 128,
    };
    let cases = [
        (0.02, ImpactRegime::NoImpact),
        (0.05, ImpactRegime::SingleSided),
        (0.5, ImpactRegime::DoubleSided),
    ];
    for (fa, regime) in cases {
        let e = exact_sweep(fa, &[0.8], o)[0];
        let l = library_sweep(fa, &[0.8], o)[0];
        println!(
            "F_a = {fa}: exact {:?} p-p {:.5} ({:.2} separations, {:.2} back impacts per period); library {:?} p-p {:.5}",
            e.regime, e.peak_to_peak_m, e.separations_per_period, e.back_impacts_per_period, l.regime, l.peak_to_peak_m
        );
        assert_eq!(e.regime, regime, "exact, F_a = {fa}");
        assert_eq!(l.regime, regime, "library, F_a = {fa}");
        assert!(
            rel(l.peak_to_peak_m, e.peak_to_peak_m) < 0.01,
            "F_a = {fa}: p-p {} vs exact {}",
            l.peak_to_peak_m,
            e.peak_to_peak_m
        );
        if regime != ImpactRegime::NoImpact {
            assert!((e.separations_per_period - 1.0).abs() < 0.05, "{e:?}");
            assert!((l.separations_per_period - 1.0).abs() < 0.05, "{l:?}");
        }
        if regime == ImpactRegime::DoubleSided {
            assert!((e.back_impacts_per_period - 1.0).abs() < 0.05, "{e:?}");
        }
    }
}

/// Jump frequencies of a sweep: (last Omega before, first Omega after) the jump up of an
/// up sweep or the jump down of a down sweep (a change of the peak-to-peak by 1.5x).
fn jump(stats: &[ResponseStats], up: bool) -> (f64, f64) {
    stats
        .windows(2)
        .find(|w| {
            let r = w[1].peak_to_peak_m / w[0].peak_to_peak_m;
            if up {
                r > 1.5
            } else {
                r < 1.0 / 1.5
            }
        })
        .map(|w| (w[0].omega_rad_s, w[1].omega_rad_s))
        .expect("a jump")
}

/// Turning points of the first-harmonic balance (jump up, jump down).
fn balance_jumps(f_alt: f64) -> (f64, f64) {
    let amps: Vec<f64> = (1..=20000).map(|i| 2e-4 * i as f64).collect();
    let path = harmonic_balance(ZETA, 1.0, F_MEAN, f_alt, &amps);
    let tp = turning_points(&path);
    assert_eq!(tp.len(), 2, "one softening overhang: {tp:?}");
    assert!(
        tp[0].1 && !tp[1].1,
        "a maximum then a minimum of Omega: {tp:?}"
    );
    (tp[0].0.omega, tp[1].0.omega)
}

fn sweep_grid(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let n = ((hi - lo) / step).round() as usize;
    (0..=n).map(|i| lo + step * i as f64).collect()
}

/// The frequency response at F_a = 0.02 swept up and down.
fn frequency_response(step: f64, o: SweepOptions) {
    let fa = 0.02;
    let up = sweep_grid(0.6, 1.1, step);
    let down: Vec<f64> = up.iter().rev().copied().collect();
    let (hb_up, hb_down) = balance_jumps(fa);
    let eu = exact_sweep(fa, &up, o);
    let ed = exact_sweep(fa, &down, o);
    let lu = library_sweep(fa, &up, o);
    let ld = library_sweep(fa, &down, o);
    let (jeu, jed) = (jump(&eu, true), jump(&ed, false));
    let (jlu, jld) = (jump(&lu, true), jump(&ld, false));
    println!("harmonic balance turning points: jump up {hb_up:.4}, jump down {hb_down:.4}");
    println!(
        "exact:   jump up between {:.4} and {:.4}, jump down between {:.4} and {:.4}",
        jeu.0, jeu.1, jed.0, jed.1
    );
    println!(
        "library: jump up between {:.4} and {:.4}, jump down between {:.4} and {:.4}",
        jlu.0, jlu.1, jld.0, jld.1
    );
    // the two solvers: the same jumps within one grid step
    assert!(
        (jlu.1 - jeu.1).abs() <= step * 1.01,
        "jump up {jlu:?} vs {jeu:?}"
    );
    assert!(
        (jld.1 - jed.1).abs() <= step * 1.01,
        "jump down {jld:?} vs {jed:?}"
    );
    // hysteresis of a softening resonance: the jump down lies below the jump up
    assert!(jed.1 < jeu.0 - 0.05, "hysteresis: up {jeu:?}, down {jed:?}");
    // the balance's jump up (the end of the no-impact branch) within 1 % plus a grid step
    let mid = 0.5 * (jeu.0 + jeu.1);
    assert!(
        rel(mid, hb_up) < 0.01 + step,
        "jump up {mid} vs harmonic balance {hb_up}"
    );
    // the impacting branch is not harmonic: its end lies above the balance's turning
    // point, within 8 %
    let mid = 0.5 * (jed.0 + jed.1);
    assert!(
        mid > hb_down && rel(mid, hb_down) < 0.08,
        "jump down {mid} vs {hb_down}"
    );
    // both solvers on the same branch away from the jumps: peak-to-peak within 1 %
    for (e, l) in eu.iter().chain(&ed).zip(lu.iter().chain(&ld)) {
        let near = [jeu.0, jeu.1, jed.0, jed.1, jlu.1, jld.1]
            .iter()
            .any(|j| (e.omega_rad_s - j).abs() < 1.5 * step);
        if !near {
            assert_eq!(e.regime, l.regime, "Omega {}", e.omega_rad_s);
            assert!(
                rel(l.peak_to_peak_m, e.peak_to_peak_m) < 0.01,
                "Omega {}: {} vs {}",
                e.omega_rad_s,
                l.peak_to_peak_m,
                e.peak_to_peak_m
            );
        }
    }
    // the response at the resonance side of the jumps impacts, the far ends do not
    let at = |s: &[ResponseStats], w: f64| {
        *s.iter()
            .min_by(|a, b| {
                (a.omega_rad_s - w)
                    .abs()
                    .total_cmp(&(b.omega_rad_s - w).abs())
            })
            .unwrap()
    };
    assert_eq!(at(&eu, 0.6).regime, ImpactRegime::NoImpact);
    assert_eq!(at(&eu, 1.0).regime, ImpactRegime::SingleSided);
    assert_eq!(at(&ed, 0.85).regime, ImpactRegime::SingleSided);
    assert_eq!(at(&eu, 0.85).regime, ImpactRegime::NoImpact);
}

#[test]
fn softening_jumps_up_and_down() {
    frequency_response(
        0.005,
        SweepOptions {
            settle_periods: 100,
            measure_periods: 10,
            samples_per_period: 64,
        },
    );
}

/// The long version: a five times finer grid and longer settling (`cargo test --test
/// contact_kahraman_singh -- --ignored --nocapture`, about a minute).
#[test]
#[ignore]
fn softening_jumps_fine_grid() {
    frequency_response(
        0.001,
        SweepOptions {
            settle_periods: 300,
            measure_periods: 20,
            samples_per_period: 128,
        },
    );
}
