//! The time simulation of trains other than the paper's, built by hand as a `System` and a
//! `Train`: a single-stage pair (two shafts, one mesh, four bearings) and three meshes in
//! series (four shafts, eight bearings), in the speed drive with the input end held. After
//! the transient the mean mesh force of each mesh equals the static one, T / r_b of its gear
//! with T the torque its gear's shaft carries, within 1 %; the mean bearing forces balance
//! the mesh forces (the bearings of an end shaft carry its one mesh force, those of all
//! shafts sum to zero) and equal the static reactions; the stepping loop allocates nothing.
//! A counting `#[global_allocator]`: its own test binary.

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations_in;

use gearbox::config::{Config, Drive, TorsionBoundary};
use gearbox::dynamics::Simulation;
use gearbox::gearbox::Gearbox;
use gearbox::solve::statics;
#[path = "common/hand_trains.rs"]
mod hand_trains;
use hand_trains::train_of;

/// Output torque of the trains (N m).
const T_OUT: f64 = 40.0;

/// The paper's gearbox in the speed drive with the input end held, at 1000 rpm.
fn paper() -> Gearbox {
    let mut c = Config::default();
    c.simulation.drive = Drive::Speed;
    c.boundary.torsion = TorsionBoundary::InputHeld;
    c.load.input_speed_rpm = 1000.0;
    c.load.output_torque_n_m = T_OUT;
    Gearbox::new(&c).unwrap()
}

/// Runs `gb` 0.05 s (transient), then 0.2 s in 1 ms communication steps, checking that the
/// steps allocate nothing; returns the time means of the mesh forces and bearing forces.
fn means(gb: &Gearbox) -> (Vec<f64>, Vec<[f64; 2]>) {
    let mut sim = Simulation::new(gb).unwrap();
    let nm = gb.train.meshes.len();
    let nb = gb.train.bearings.len();
    assert_eq!(sim.outputs().mesh_force_n.len(), nm);
    assert_eq!(sim.outputs().bearing_force_n.len(), nb);
    sim.advance(0.05).unwrap();
    let mut force = vec![0.0; nm];
    let mut bearing = vec![[0.0; 2]; nb];
    let dt = sim.time_step();
    let mut steps = 0.0;
    let count = allocations_in(|| {
        for _ in 0..200 {
            sim.advance(1e-3).unwrap();
        }
    });
    assert_eq!(count, 0, "the stepping loop allocated {count} times");
    // means over every internal step of a further 0.2 s
    let n = (0.2 / dt).round() as usize;
    for _ in 0..n {
        sim.step().unwrap();
        let o = sim.outputs();
        for (f, x) in force.iter_mut().zip(&o.mesh_force_n) {
            *f += x;
        }
        for (b, x) in bearing.iter_mut().zip(&o.bearing_force_n) {
            b[0] += x[0];
            b[1] += x[1];
        }
        steps += 1.0;
    }
    sim.check_state().unwrap();
    force.iter_mut().for_each(|f| *f /= steps);
    bearing.iter_mut().flatten().for_each(|b| *b /= steps);
    (force, bearing)
}

/// The checks of the module doc.
fn check(gb: &Gearbox) {
    let (force, bearing) = means(gb);
    let sys = &gb.system;
    let t = &gb.train;
    let st = statics::solve(sys, &gb.assembly).unwrap();
    for (k, m) in t.meshes.iter().enumerate() {
        let g = &sys.gears[m.gear];
        // power through the train: the gear's shaft carries T_out times its speed ratio over
        // the output's
        let torque =
            T_OUT * t.shafts[t.output_end.shaft].speed_ratio / t.shafts[g.at.shaft].speed_ratio;
        let expected = torque / g.base_radius_m;
        let rel = (force[k] - expected).abs() / expected;
        println!(
            "mesh {k}: mean {:.3} N, T / r_b {expected:.3} N, rel {rel:.2e}",
            force[k]
        );
        assert!(
            rel < 0.01,
            "mesh {k}: mean force {} N, T / r_b = {expected} N ({rel:e})",
            force[k]
        );
        assert!((st.mesh_forces_n[k] - expected).abs() < 1e-3 * expected);
    }
    // the bearings of the end shafts carry their one mesh force
    let on_shaft = |s: usize| {
        let mut sum = [0.0; 2];
        for (b, spec) in bearing.iter().zip(&sys.bearings) {
            if spec.at.shaft == s {
                sum[0] += b[0];
                sum[1] += b[1];
            }
        }
        sum
    };
    let last = sys.shafts.len() - 1;
    for (s, k) in [(0, 0), (last, t.meshes.len() - 1)] {
        let r = on_shaft(s);
        let rel = (r[0].hypot(r[1]) - force[k]).abs() / force[k];
        assert!(
            rel < 0.01,
            "shaft {s}: bearing resultant {r:?} N against mesh force {} N",
            force[k]
        );
    }
    // all bearings together: the mesh forces are internal
    let total = (0..sys.shafts.len()).fold([0.0; 2], |a, s| {
        let r = on_shaft(s);
        [a[0] + r[0], a[1] + r[1]]
    });
    let scale = force.iter().cloned().fold(0.0, f64::max);
    assert!(
        total[0].hypot(total[1]) < 0.01 * scale,
        "bearing forces sum to {total:?} N"
    );
    // and each bearing's mean force is its static reaction
    for (b, r) in bearing.iter().zip(&st.bearings) {
        let d = (b[0] - r.force_n[0]).hypot(b[1] - r.force_n[1]);
        assert!(
            d < 0.01 * scale,
            "{}: mean {b:?} N, static {:?} N",
            r.name,
            r.force_n
        );
    }
}

#[test]
fn a_single_stage_pair_runs_at_its_static_mesh_force() {
    let p = paper();
    let gb = train_of(&p, &[0, 1], &[0], T_OUT);
    assert_eq!(
        (
            gb.system.shafts.len(),
            gb.system.meshes.len(),
            gb.system.bearings.len()
        ),
        (2, 1, 4)
    );
    check(&gb);
}

#[test]
fn three_meshes_in_series_run_at_their_static_mesh_forces() {
    let p = paper();
    let gb = train_of(&p, &[0, 1, 1, 2], &[0, 1, 1], T_OUT);
    assert_eq!(
        (
            gb.system.shafts.len(),
            gb.system.meshes.len(),
            gb.system.bearings.len()
        ),
        (4, 3, 8)
    );
    check(&gb);
}

/// What the next steps of `sim` give: the extremes of each of three internal steps, then
/// the window of a 1 ms communication step, the force range and the outputs.
fn next_steps(
    sim: &mut Simulation,
) -> (
    Vec<Vec<[f64; 2]>>,
    gearbox::dynamics::StepWindow,
    Vec<[f64; 2]>,
    Vec<f64>,
) {
    let mut extremes = Vec::new();
    for _ in 0..3 {
        sim.step().unwrap();
        extremes.push(sim.step_extremes().to_vec());
    }
    sim.advance(1e-3).unwrap();
    (
        extremes,
        sim.step_window().clone(),
        sim.force_range().to_vec(),
        sim.outputs().mesh_force_n.clone(),
    )
}

/// A three-mesh simulation saved mid-run takes the same next steps bit for bit when the
/// state is restored in place (after running on) and in a fresh simulation, in the speed
/// drive (input end held) and in the torque drive (torsion free): the first step's extremes
/// start from the mesh forces the state holds, not from the forces where the simulation was
/// before the restore.
#[test]
fn three_meshes_restored_mid_run_replay_the_step_extremes_bit_for_bit() {
    let mut c = Config::default();
    c.simulation.drive = Drive::Torque;
    c.boundary.torsion = TorsionBoundary::Free;
    for p in [paper(), Gearbox::new(&c).unwrap()] {
        restored_mid_run_replays(&train_of(&p, &[0, 1, 1, 2], &[0, 1, 1], T_OUT));
    }
}

fn restored_mid_run_replays(gb: &Gearbox) {
    let gb = gb.clone();
    let mut a = Simulation::new(&gb).unwrap();
    // before the first step (the force range is still [inf, -inf]) a state restores too
    let start = a.save_state();
    a.restore_state(&start).unwrap();
    assert_eq!(a.force_range()[0], [f64::INFINITY, f64::NEG_INFINITY]);
    a.advance(3e-3).unwrap();
    let saved = a.save_state();
    let want = next_steps(&mut a);
    a.restore_state(&saved).unwrap();
    let in_place = next_steps(&mut a);
    let mut b = Simulation::new(&gb).unwrap();
    b.restore_state(&saved).unwrap();
    let fresh = next_steps(&mut b);
    let bits = |r: &(
        Vec<Vec<[f64; 2]>>,
        gearbox::dynamics::StepWindow,
        Vec<[f64; 2]>,
        Vec<f64>,
    )| {
        let w = &r.1;
        r.0.iter()
            .flatten()
            .chain(&r.2)
            .flatten()
            .chain(w.max_n.iter().chain(&w.min_n).chain(&w.mean_n).chain(&r.3))
            .map(|x| x.to_bits())
            .collect::<Vec<u64>>()
    };
    assert_eq!(want.0.len(), 3);
    assert_eq!(
        bits(&in_place),
        bits(&want),
        "restored in place: {in_place:?} vs {want:?}"
    );
    assert_eq!(
        bits(&fresh),
        bits(&want),
        "restored in a fresh simulation: {fresh:?} vs {want:?}"
    );
}
