//! Cost of the torque drive's energy accounting (src/dynamics/energy.rs) per Newmark step:
//! the same torque-driven run (0.2 s at dt = 1e-5 s, paper model) with the accounting on and
//! off, median of 5 each. `cargo bench --bench energy_cost`; under `cargo test` it does nothing.

use std::time::Instant;

use gearbox::config::{Config, Drive, TorsionBoundary};
use gearbox::dynamics::Simulation;
use gearbox::gearbox::Gearbox;

fn one_run(g: &Gearbox, energy: bool) -> f64 {
    let mut sim = Simulation::new(g).unwrap();
    if !energy {
        sim.disable_energy_accounting();
    }
    let t0 = Instant::now();
    for _ in 0..200 {
        sim.advance(1e-3).unwrap();
    }
    let wall = t0.elapsed().as_secs_f64();
    assert!(sim.outputs().mesh_force_n[0].is_finite());
    wall
}

fn median(mut x: Vec<f64>) -> f64 {
    x.sort_by(f64::total_cmp);
    x[x.len() / 2]
}

fn main() {
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    let mut c = Config::default();
    c.boundary.torsion = TorsionBoundary::Inertias;
    c.simulation.drive = Drive::Torque;
    let g = Gearbox::new(&c).unwrap();
    let steps = 200.0 * 100.0;
    let on = median((0..5).map(|_| one_run(&g, true)).collect());
    let off = median((0..5).map(|_| one_run(&g, false)).collect());
    println!(
        "torque drive, 2e4 steps: energy accounting on {:.3} us/step, off {:.3} us/step ({:+.1} %)",
        on / steps * 1e6,
        off / steps * 1e6,
        100.0 * (on / off - 1.0)
    );
}
