//! Energy accounting of the torque drive (src/dynamics/energy.rs): over a run with a torque
//! step, W_input - W_output - W_damping + W_excitation = change of kinetic + potential energy,
//! with damping losses positive; for every integrator (to rounding; 1e-4 for the modal reduction); across an FMU-style state save/restore.

use gearbox::config::{Config, Drive, TorsionBoundary};
use gearbox::dynamics::{Energies, Integrator, Simulation};
use gearbox::gearbox::Gearbox;

fn config() -> Config {
    let mut c = Config::default();
    c.boundary.torsion = TorsionBoundary::Inertias;
    c.simulation.drive = Drive::Torque;
    c
}

fn residual(e0: &Energies, e: &Energies) -> f64 {
    e.input_j - e.output_j - e.damping_j + e.excitation_j
        - (e.kinetic_j + e.potential_j - e0.kinetic_j - e0.potential_j)
}

/// 0.1 s: balanced torques, then 30 % more input torque, in 1 ms communication steps
/// (one of 0.35 ms, not a multiple of the internal step).
fn run(sim: &mut Simulation) -> (Energies, Energies) {
    let e0 = *sim.energies();
    let t_in = sim.outputs().input_torque_n_m;
    for k in 0..100 {
        if k == 20 {
            sim.set_input_torque(1.3 * t_in);
        }
        sim.advance(if k == 50 { 3.5e-4 } else { 1e-3 }).unwrap();
    }
    (e0, *sim.energies())
}

fn t_in(g: &Gearbox) -> f64 {
    g.config.load.output_torque_n_m / g.config.overall_ratio()
}

#[test]
fn energy_balance_closes_for_each_integrator() {
    let g = Gearbox::new(&config()).unwrap();
    for integrator in [Integrator::Banded, Integrator::Dense, Integrator::Modal(40)] {
        let mut sim = Simulation::with_integrator(&g, integrator).unwrap();
        let (e0, e) = run(&mut sim);
        let r = residual(&e0, &e);
        eprintln!("{integrator:?}: {e:?}, residual {r:e} J");
        assert!(e.input_j > 30.0, "{e:?}");
        assert!(e.output_j > 0.7 * e.input_j, "{e:?}");
        assert!(e.damping_j > 0.0, "{e:?}");
        assert!(e.kinetic_j > e0.kinetic_j, "the train speeds up");
        // full models: rounding; the modal reduction's damping of its static shapes is not
        // exactly the full model's Rayleigh damping (7e-6 relative measured)
        let tol = if matches!(integrator, Integrator::Modal(_)) {
            1e-4
        } else {
            1e-8
        };
        assert!(
            r.abs() < tol * e.input_j,
            "{integrator:?}: residual {r} of {}",
            e.input_j
        );
        // the powers are the torques times the end speeds
        let w_in = sim.outputs().shaft_speed_rad_s[0];
        eprintln!(
            "input power {} W, torque x pinion speed {} W",
            e.input_power_w,
            1.3 * t_in(&g) * w_in
        );
        // within the torsional vibration of the input end against the pinion node
        assert!(
            (e.input_power_w / (1.3 * t_in(&g) * w_in) - 1.0).abs() < 5e-2,
            "{}",
            e.input_power_w
        );
    }
}

#[test]
fn energy_survives_a_state_round_trip_and_is_zero_in_the_speed_drive() {
    let g = Gearbox::new(&config()).unwrap();
    let mut a = Simulation::new(&g).unwrap();
    a.advance(0.02).unwrap();
    let saved = a.save_state();
    a.advance(0.01).unwrap();
    let mut b = Simulation::new(&g).unwrap();
    b.restore_state(&saved).unwrap();
    b.advance(0.01).unwrap();
    assert_eq!(a.energies(), b.energies());
    let speed = Gearbox::new(&Config::default()).unwrap();
    let mut s = Simulation::new(&speed).unwrap();
    s.advance(0.01).unwrap();
    assert_eq!(*s.energies(), Energies::default());
}
