//! The contact model of the time integrator against the exact solution of a gear pair with
//! backlash.
//!
//! System: two gears (J1 = 1e-3 kg m^2 on r1 = 30 mm, J2 = 4e-3 kg m^2 on r2 = 60 mm, two
//! rotational DOFs with a free rigid rotation), one mesh along u = [r1, r2] with drive-flank
//! stiffness k = 2e8 N/m, back-flank stiffness k_b = 1.8e8 N/m, normal backlash 10 um, mesh
//! damping (5 % of critical in drive contact) switched with the contact, a small damping
//! acting at all times, an input torque 15 N m + 40 N m cos(w t) balanced on average by the
//! load torque, and a transmission error of 2 um at another frequency. Reduced to the line of
//! action this is `m x'' + c x' + N(x, x', t) = F(t)` with m = 1/(r1^2/J1 + r2^2/J2),
//! solved exactly, piecewise, by `gearbox::studies::gear_pair`. The integrator side is the
//! library's banded Newmark stepper (average acceleration) stepped through the library's
//! contact state iteration, the code path of the gearbox meshes.

#[path = "support/pair_stepper.rs"]
mod pair_stepper;

use faer::Mat;
use gearbox::dynamics::contact::ContactState;
use gearbox::studies::gear_pair::*;
use pair_stepper::*;
use std::f64::consts::PI;

const J1: f64 = 1e-3;
const R1: f64 = 0.03;
const J2: f64 = 4e-3;
const R2: f64 = 0.06;
const K: f64 = 2e8;
const KB: f64 = 1.8e8;
const B: f64 = 10e-6;
const T_MEAN: f64 = 15.0;
const T_ALT: f64 = 40.0;
const C_ALWAYS: f64 = 30.0;

fn m_e() -> f64 {
    GearPair::equivalent_mass(J1, R1, J2, R2).unwrap()
}

fn omega_n() -> f64 {
    (K / m_e()).sqrt()
}

/// Forcing frequency (rad/s): 0.85 of the drive-contact natural frequency.
fn omega() -> f64 {
    0.85 * omega_n()
}

/// A variant of the case: mesh damping ratio in contact (of critical, drive flank) and
/// transmission-error amplitude (m).
#[derive(Debug, Clone, Copy)]
struct Case {
    mesh_damping_ratio: f64,
    te_m: f64,
    /// normal backlash (m); infinite: single flank
    backlash_m: f64,
}

/// Contact force continuous at impacts (no mesh dashpot), harmonic TE.
const SMOOTH: Case = Case {
    mesh_damping_ratio: 0.0,
    te_m: 2e-6,
    backlash_m: B,
};
/// The gearbox's mesh: a dashpot that acts while a flank is in contact.
const DASHPOT: Case = Case {
    mesh_damping_ratio: 0.05,
    te_m: 2e-6,
    backlash_m: B,
};

/// The pair on the line of action.
fn pair(case: Case) -> GearPair {
    let m = m_e();
    let w = omega();
    GearPair {
        mass_kg: m,
        stiffness_n_per_m: K,
        back_stiffness_n_per_m: KB,
        backlash_m: case.backlash_m,
        mesh_damping_n_s_per_m: case.mesh_damping_ratio * 2.0 * (K * m).sqrt(),
        damping_n_s_per_m: C_ALWAYS,
        damping_on_approach: false,
        clip_force: true,
        // F = m (r1 T1 / J1 + r2 T2 / J2) with T1 = T_m + T_a cos w t, T2 = T_m r2 / r1
        force: Signal::with_cosine(T_MEAN / R1, m * R1 * T_ALT / J1, w),
        transmission_error: Signal {
            mean: 0.0,
            harmonics: vec![Harmonic::new(case.te_m, 2.7 * w, 0.3)],
        },
    }
}

/// The two-DOF system on the library's stepper, at rest in static equilibrium.
fn stepper(case: Case, dt: f64) -> PairStepper {
    let p = pair(case);
    let mut m = Mat::<f64>::zeros(2, 2);
    m[(0, 0)] = J1;
    m[(1, 1)] = J2;
    let u = vec![R1, R2];
    let mut c = Mat::<f64>::zeros(2, 2);
    for a in 0..2 {
        for b in 0..2 {
            c[(a, b)] = C_ALWAYS * u[a] * u[b];
        }
    }
    let w = omega();
    let load: Load = Box::new(move |t, f| {
        f[0] = T_MEAN + T_ALT * (w * t).cos();
        f[1] = T_MEAN * R2 / R1;
    });
    // the start along u with no rigid rotation: q = u x0 / |u|^2
    let x0 = x_start(case);
    let uu = R1 * R1 + R2 * R2;
    let q0 = [R1 * x0 / uu, R2 * x0 / uu];
    PairStepper::new(m, c, u, &p, load, dt, &q0, &[0.0, 0.0], ContactState::Drive)
}

/// Start at rest on the drive flank, deflected by the mean load beyond the TE at t = 0 (m).
fn x_start(case: Case) -> f64 {
    let p = pair(case);
    p.transmission_error.value(0.0) + p.force.mean / K
}

fn exact(case: Case) -> ExactSolver {
    pair(case).solver(SearchOptions::default()).unwrap()
}

/// Forcing period (s).
fn period() -> f64 {
    2.0 * PI / omega()
}

/// A switch seen by the integrator: the state change of a step, its instant estimated from
/// the cubic Hermite interpolant of the step (the gap for an impact, the flank force for a
/// release).
#[derive(Debug, Clone, Copy)]
struct StepSwitch {
    time_s: f64,
    from: ContactState,
    to: ContactState,
}

fn to_region(s: ContactState) -> Region {
    match s {
        ContactState::Back => Region::Back,
        ContactState::Free => Region::Free,
        ContactState::Drive => Region::Drive,
    }
}

struct Run {
    /// x at the sample times
    x: Vec<f64>,
    switches: Vec<StepSwitch>,
    solves: u64,
    steps: u64,
    unresolved: u64,
}

/// Runs the integrator to `t_end` with time step `dt`, sampling x every `every` steps.
fn integrate(case: Case, dt: f64, t_end: f64, every: usize) -> Run {
    let p = pair(case);
    let mut s = stepper(case, dt);
    let steps = (t_end / dt).round() as usize;
    let mut x = vec![s.x_v().0];
    let mut switches = Vec::new();
    let cm = p.mesh_damping_n_s_per_m;
    for n in 1..=steps {
        let t0 = s.time();
        let (x0, v0) = s.x_v();
        let (from, _) = s.step();
        let (x1, v1) = s.x_v();
        let to = s.state[0];
        if from != to {
            let e = &p.transmission_error;
            let at = |th: f64| hermite(x0, v0, x1, v1, dt, th);
            let t = |th: f64| t0 + th * dt;
            // the function whose zero is the switch: gap on entry, flank force on release
            let th = match (from, to) {
                (ContactState::Drive, _) => bisect(|th| {
                    let (x, v) = at(th);
                    K * (x - e.value(t(th))) + cm * v
                }),
                (ContactState::Back, _) => bisect(|th| {
                    let (x, v) = at(th);
                    KB * (x - e.value(t(th)) + B) + cm * v
                }),
                (_, ContactState::Drive) => bisect(|th| at(th).0 - e.value(t(th))),
                (_, ContactState::Back) => bisect(|th| at(th).0 - e.value(t(th)) + B),
                _ => None,
            };
            switches.push(StepSwitch {
                time_s: t(th.unwrap_or(0.5)),
                from,
                to,
            });
        }
        if n % every == 0 {
            x.push(x1);
        }
    }
    Run {
        x,
        switches,
        solves: s.solves,
        steps: steps as u64,
        unresolved: s.unresolved,
    }
}

/// The exact x at t = j * dt_sample, j = 0..=n, and the exact switches up to n dt_sample.
fn exact_history(case: Case, dt_sample: f64, n: usize) -> (Vec<f64>, Vec<Switch>) {
    let s = exact(case);
    let times: Vec<f64> = (0..=n).map(|j| j as f64 * dt_sample).collect();
    let start = s.state(0.0, x_start(case), 0.0);
    let (states, switches) = s.history(start, &times).unwrap();
    (states.iter().map(|q| q.x_m).collect(), switches)
}

fn sci(x: &[f64]) -> String {
    let v: Vec<String> = x.iter().map(|x| format!("{x:.3e}")).collect();
    format!("[{}]", v.join(", "))
}

fn peak_to_peak(x: &[f64]) -> f64 {
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    hi - lo
}

/// Largest difference of two histories relative to the exact peak-to-peak.
fn history_error(x: &[f64], exact: &[f64]) -> f64 {
    assert_eq!(x.len(), exact.len());
    let scale = peak_to_peak(exact);
    x.iter()
        .zip(exact)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / scale
}

/// Largest difference of the switching instants relative to the forcing period; panics
/// unless both have the same switches in the same order.
fn switch_error(run: &[StepSwitch], exact: &[Switch]) -> f64 {
    assert_eq!(
        run.len(),
        exact.len(),
        "switch counts differ: integrator {} exact {}",
        run.len(),
        exact.len()
    );
    let mut worst = 0.0f64;
    for (a, b) in run.iter().zip(exact) {
        assert_eq!(
            (to_region(a.from), to_region(a.to)),
            (b.from, b.to),
            "switch sequence differs at {a:?} / {b:?}"
        );
        worst = worst.max((a.time_s - b.time_s).abs());
    }
    worst / period()
}

/// Time of 12 forcing periods: the response reaches both flanks (checked below).
fn t_end() -> f64 {
    12.0 * period()
}

#[test]
fn both_cases_visit_all_three_contact_regions() {
    for case in [SMOOTH, DASHPOT] {
        let n = 2400;
        let (_, sw) = exact_history(case, t_end() / n as f64, n);
        let back = sw.iter().filter(|s| s.to == Region::Back).count();
        let sep = sw.iter().filter(|s| s.from == Region::Drive).count();
        println!(
            "{case:?}: exact solution has {} switches, {sep} separations, {back} back-flank impacts in 12 periods",
            sw.len()
        );
        assert!(back >= 10, "back-flank impacts: {back}");
        assert!(sep >= 10, "separations: {sep}");
    }
}

/// History and switch errors of a run with `every`-step sampling at dt = dt_sample / every.
fn errors(case: Case, dt_sample: f64, n_samples: usize, every: usize) -> (f64, f64, Run) {
    let (x, sw) = exact_history(case, dt_sample, n_samples);
    let run = integrate(case, dt_sample / every as f64, t_end(), every);
    (
        history_error(&run.x, &x),
        switch_error(&run.switches, &sw),
        run,
    )
}

/// At dt = T_n / 10000 the integrated history and its switching instants agree with the
/// exact solution to 1e-6 (relative to the peak-to-peak response and to the forcing period),
/// every step state-consistent at the first or second solve.
#[test]
fn small_step_matches_the_exact_solution() {
    let tn = 2.0 * PI / omega_n();
    let every = 50;
    // a step that divides the end time: 10000 steps per natural period, rounded
    let n_samples = (t_end() / tn * 10000.0 / every as f64).round() as usize;
    let dt_sample = t_end() / n_samples as f64;
    let (eh, es, run) = errors(SMOOTH, dt_sample, n_samples, every);
    println!(
        "dt = T_n/{:.0}: history error {eh:.3e}, switch-time error {es:.3e} (of a period), {} switches, {:.4} solves per step, {} cycled steps",
        tn * every as f64 / dt_sample,
        run.switches.len(),
        run.solves as f64 / run.steps as f64,
        run.unresolved
    );
    assert!(eh < 1e-6, "history error {eh}");
    assert!(es < 1e-6, "switch-time error {es}");
    assert_eq!(run.unresolved, 0, "every step state-consistent");
    assert!(run.solves < run.steps + 2 * run.switches.len() as u64 + 2);
}

/// Observed orders over dt0, dt0/2, dt0/4, dt0/8 (dt0 = T_n / 200).
fn orders(case: Case) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let tn = 2.0 * PI / omega_n();
    let n_samples = (t_end() / tn * 25.0).round() as usize; // a sample every 8 steps of dt0
    let dt_sample = t_end() / n_samples as f64;
    let (mut eh, mut es) = (Vec::new(), Vec::new());
    for level in 0..4 {
        let (h, s, run) = errors(case, dt_sample, n_samples, 8 << level);
        println!(
            "{case:?} dt = T_n/{}: {:.4} solves per step, {} of {} steps closed with a cycle of states",
            200 << level,
            run.solves as f64 / run.steps as f64,
            run.unresolved,
            run.steps
        );
        eh.push(h);
        es.push(s);
    }
    let order = |e: &[f64]| -> Vec<f64> { e.windows(2).map(|w| (w[0] / w[1]).log2()).collect() };
    let (oh, os) = (order(&eh), order(&es));
    println!("{case:?}: history errors {}, orders {oh:.3?}", sci(&eh));
    println!("{case:?}: switch-time errors {}, orders {os:.3?}", sci(&es));
    (eh, oh, es, os)
}

/// Continuous contact force (no mesh dashpot): the state-consistent average-acceleration
/// step converges at second order in the history and in the switching instants.
#[test]
fn continuous_contact_force_converges_at_second_order() {
    let (eh, oh, es, os) = orders(SMOOTH);
    for (i, o) in oh.iter().enumerate() {
        assert!(*o > 1.8, "history order {o} at level {i} ({eh:?})");
    }
    for (i, o) in os.iter().enumerate() {
        assert!(*o > 1.8, "switch-time order {o} at level {i} ({es:?})");
    }
}

/// With the mesh dashpot acting in contact, the contact force jumps by c_m times the impact
/// speed when a flank is hit: a state-consistent step that does not split at the impact
/// integrates that jump at first order. Measured: the errors fall, at an order of about one
/// on the finest levels.
#[test]
fn mesh_dashpot_in_contact_converges_at_first_order_or_better() {
    let (eh, oh, es, os) = orders(DASHPOT);
    assert!(
        eh.windows(2).all(|w| w[1] < w[0]),
        "history errors fall: {eh:?}"
    );
    assert!(
        es.windows(2).all(|w| w[1] < w[0]),
        "switch errors fall: {es:?}"
    );
    assert!(oh[2] > 0.8, "history order on the finest pair {oh:?}");
    assert!(os[2] > 0.8, "switch-time order on the finest pair {os:?}");
}

/// Discrete energy balance of the average-acceleration step through separations and
/// impacts, assembled here from the stepper's states (t_n, q_n, v_n) and the contact law
/// evaluated at each end point (region from the gap and the flank force, as in the exact
/// solver), not from the integrator's own bookkeeping. Per step, exactly for beta = 1/4,
/// gamma = 1/2:
///
/// ```text
/// T_{n+1} - T_n = dq^T (f_n + f_{n+1}) / 2                  work of the torques
///               - h/4 (v_n + v_{n+1})^T C_s (v_n + v_{n+1})  damping acting at all times
///               - dx (N_n + N_{n+1}) / 2                     the mesh (spring + dashpot)
/// ```
///
/// with dx = u^T dq and N the mesh force of the law at each end point. The mesh term splits
/// into the change of its potential V = k_state g^2 / 2 (zero when free), the dashpot's
/// dissipation h/4 c (x'_n + x'_{n+1})^2 while one flank stays in contact, and a remainder
/// that is non-zero only in the steps where the contact state changes: the energy the
/// scheme makes or loses at an impact or a release. So T + V + damping + mesh dashpot +
/// switching remainder - work is constant to round-off when the integrator's accelerations
/// satisfy the contact law at every end point; the switching remainder itself converges to
/// zero with dt.
struct Balance {
    /// largest |T + V + D + R - W - (T + V)_0| over the run / largest of T + V, W
    closure: f64,
    /// total switching remainder R (J), the sum of its magnitudes over the switching steps
    /// (J), and the energy dissipated by both dampers (J)
    remainder_j: f64,
    remainder_abs_j: f64,
    dissipated_j: f64,
    /// largest |R| of a step without a change of state (J)
    remainder_off_switch_j: f64,
    switches: usize,
}

fn balance(case: Case, dt: f64, t_end: f64) -> Balance {
    let p = pair(case);
    let ex = exact(case);
    let mut s = stepper(case, dt);
    let cm = p.mesh_damping_n_s_per_m;
    let u = [R1, R2];
    let w = omega();
    let torque = |t: f64| [T_MEAN + T_ALT * (w * t).cos(), T_MEAN * R2 / R1];
    // mesh force, potential and dashpot coefficient of the law at an end point
    let mesh = |t: f64, x: f64, v: f64| {
        let g = x - p.transmission_error.value(t);
        match ex.region(t, x, v) {
            Region::Drive => (K * g + cm * v, 0.5 * K * g * g, cm, Region::Drive),
            Region::Back => (
                KB * (g + B) + cm * v,
                0.5 * KB * (g + B).powi(2),
                cm,
                Region::Back,
            ),
            Region::Free => (0.0, 0.0, 0.0, Region::Free),
        }
    };
    let kinetic = |v: &[f64]| 0.5 * (J1 * v[0] * v[0] + J2 * v[1] * v[1]);
    let (mut work, mut damp, mut rem, mut rem_abs) = (0.0, 0.0, 0.0, 0.0);
    let (mut worst, mut scale, mut off_switch, mut switches) = (0.0f64, 0.0f64, 0.0f64, 0);
    let (q0, v0) = (s.s.q().to_vec(), s.s.v().to_vec());
    let (x0, xv0) = s.x_v();
    let e0 = kinetic(&v0) + mesh(0.0, x0, xv0).1;
    let (mut q, mut v, mut t) = (q0, v0, 0.0);
    let steps = (t_end / dt).round() as usize;
    for _ in 0..steps {
        s.step();
        let (q1, v1, t1) = (s.s.q().to_vec(), s.s.v().to_vec(), s.time());
        let dq = [q1[0] - q[0], q1[1] - q[1]];
        let (fa, fb) = (torque(t), torque(t1));
        work += 0.5 * (dq[0] * (fa[0] + fb[0]) + dq[1] * (fa[1] + fb[1]));
        let vs = [v[0] + v1[0], v[1] + v1[1]];
        let us = u[0] * vs[0] + u[1] * vs[1];
        damp += dt / 4.0 * C_ALWAYS * us * us;
        let dot = |a: &[f64]| u[0] * a[0] + u[1] * a[1];
        let (xa, va, xb, vb) = (dot(&q), dot(&v), dot(&q1), dot(&v1));
        let (na, pa, ca, ra) = mesh(t, xa, va);
        let (nb, pb, cb, rb) = mesh(t1, xb, vb);
        let mesh_work = 0.5 * (xb - xa) * (na + nb);
        let dash = if ca == cb {
            dt / 4.0 * ca * (va + vb).powi(2)
        } else {
            0.0
        };
        damp += dash;
        let r = mesh_work - (pb - pa) - dash;
        rem += r;
        rem_abs += r.abs();
        if ra == rb {
            off_switch = off_switch.max(r.abs());
        } else {
            switches += 1;
        }
        let total = kinetic(&v1) + pb;
        scale = scale.max(total).max(work.abs());
        worst = worst.max((total + damp + rem - work - e0).abs());
        (q, v, t) = (q1, v1, t1);
    }
    Balance {
        closure: worst / scale,
        remainder_j: rem,
        remainder_abs_j: rem_abs,
        dissipated_j: damp,
        remainder_off_switch_j: off_switch,
        switches,
    }
}

/// The balance closes to round-off through separations and back-flank impacts, with and
/// without the mesh dashpot; the energy the scheme makes or loses at the switches falls at
/// second order with dt for a continuous contact force.
#[test]
fn discrete_energy_balance_closes_through_impacts() {
    let tn = 2.0 * PI / omega_n();
    // constant transmission error: its work would be one more term
    let cases = [
        Case {
            te_m: 0.0,
            ..SMOOTH
        },
        Case {
            te_m: 0.0,
            ..DASHPOT
        },
    ];
    for case in cases {
        let mut rem = Vec::new();
        for level in 0..4 {
            let dt = tn / (200.0 * f64::from(1u32 << level));
            let b = balance(case, dt, t_end());
            println!(
                "{case:?} dt = T_n/{:.0}: closure {:.2e}, switching remainder {:.3e} J (magnitudes {:.3e} J) of {:.3e} J dissipated, {} switching steps, off-switch remainder {:.1e} J",
                tn / dt, b.closure, b.remainder_j, b.remainder_abs_j, b.dissipated_j, b.switches, b.remainder_off_switch_j
            );
            assert!(b.closure < 1e-11, "balance closure {}", b.closure);
            assert!(b.switches >= 20, "impacts expected: {}", b.switches);
            assert!(
                b.remainder_off_switch_j <= 1e-12 * b.dissipated_j.max(1e-12),
                "a step without a switch leaves a remainder {}",
                b.remainder_off_switch_j
            );
            rem.push(b.remainder_abs_j);
        }
        // the clipped law drops the spring energy of a flank released by its force while
        // still compressed (k g = -c g' > 0 there): a physical loss of the law, from the
        // exact release points
        let n = 2400;
        let (_, sw) = exact_history(case, t_end() / n as f64, n);
        let release: f64 = sw
            .iter()
            .map(|s| match s.from {
                Region::Drive => 0.5 * K * s.x_m.max(0.0).powi(2),
                Region::Back => 0.5 * KB * (s.x_m + B).min(0.0).powi(2),
                Region::Free => 0.0,
            })
            .sum();
        println!("release loss of the exact solution {release:.4e} J");
        let rem: Vec<f64> = rem.iter().map(|r| (r - release).abs()).collect();
        let o: Vec<f64> = rem.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        println!("switching remainder magnitude orders {o:.3?}");
        if case.mesh_damping_ratio == 0.0 {
            // the coarsest pair is still pre-asymptotic (1.79 measured)
            assert!(
                o.iter().all(|&o| o > 1.7) && o[2] > 1.9,
                "orders {o:?} of {rem:?}"
            );
        } else {
            assert!(o.iter().all(|&o| o > 0.8), "orders {o:?} of {rem:?}");
        }
    }
}

/// Single flank (no back flank, the teeth fly apart as far as they go): the same agreement.
#[test]
fn single_flank_matches_the_exact_solution() {
    let case = Case {
        backlash_m: f64::INFINITY,
        ..SMOOTH
    };
    let tn = 2.0 * PI / omega_n();
    let every = 50;
    let n_samples = (t_end() / tn * 10000.0 / every as f64).round() as usize;
    let dt_sample = t_end() / n_samples as f64;
    let (eh, es, run) = errors(case, dt_sample, n_samples, every);
    let far = run.x.iter().fold(f64::INFINITY, |a: f64, &b| a.min(b));
    println!(
        "single flank, dt = T_n/10000: history error {eh:.3e}, switch-time error {es:.3e}, {} switches, deepest separation {far:.3e} m",
        run.switches.len()
    );
    assert!(
        far < -2.0 * B,
        "flies beyond where a back flank would be: {far}"
    );
    assert!(run.switches.len() >= 10);
    assert!(eh < 1e-6 && es < 1e-6, "{eh} {es}");
}

/// Like [`integrate`], but a step in which a flank is hit is split at the impact instant
/// (cubic Hermite root of the gap over the state-consistent step): a sub-step in free flight
/// up to the impact, a restart of the integrator there (its acceleration from the
/// equilibrium in contact, where the dashpot force jumps), and the rest of the step in
/// contact. Changes dt twice per impact (refactorisations of the small system here).
fn integrate_split(case: Case, dt: f64, t_end: f64, every: usize) -> Vec<f64> {
    use gearbox::dynamics::contact::ContactStepper;
    let p = pair(case);
    let mut s = stepper(case, dt);
    let steps = (t_end / dt).round() as usize;
    let mut x = vec![s.x_v().0];
    for n in 1..=steps {
        let (x0, v0) = s.x_v();
        let t0 = s.time();
        let (from, _) = s.step();
        let to = s.state[0];
        if from == ContactState::Free && to != ContactState::Free {
            let (x1, v1) = s.x_v();
            let e = &p.transmission_error;
            let off = if to == ContactState::Back { B } else { 0.0 };
            let th = bisect(|th| hermite(x0, v0, x1, v1, dt, th).0 - e.value(t0 + th * dt) + off);
            if let Some(th) = th.filter(|&th| th > 1e-6 && th < 1.0 - 1e-6) {
                s.s.undo_step();
                s.s.set_dt(th * dt).unwrap();
                s.take_step(&[from]).unwrap();
                s.restart_in(to);
                s.s.set_dt((1.0 - th) * dt).unwrap();
                s.step();
                s.s.set_dt(dt).unwrap();
            }
        }
        if n % every == 0 {
            x.push(s.x_v().0);
        }
    }
    x
}

/// A measurement for the choice of the impact treatment: with the mesh dashpot in contact,
/// splitting the impact step at the impact instant and restarting there with the contact's
/// acceleration restores second order (the state iteration alone gives first order, see
/// [`mesh_dashpot_in_contact_converges_at_first_order_or_better`]).
#[test]
fn splitting_the_impact_step_restores_second_order_with_the_dashpot() {
    let tn = 2.0 * PI / omega_n();
    let n_samples = (t_end() / tn * 25.0).round() as usize;
    let dt_sample = t_end() / n_samples as f64;
    let (xe, _) = exact_history(DASHPOT, dt_sample, n_samples);
    let mut eh = Vec::new();
    for level in 0..4 {
        let every = 8 << level;
        let x = integrate_split(DASHPOT, dt_sample / every as f64, t_end(), every);
        eh.push(history_error(&x, &xe));
    }
    let o: Vec<f64> = eh.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!(
        "impact step split, {DASHPOT:?}: history errors {} orders {o:.3?}",
        sci(&eh)
    );
    assert!(o.iter().all(|&o| o > 1.8), "orders {o:?} ({eh:?})");
}
