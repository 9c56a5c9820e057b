//! Tooth contact in the gearbox: the backlash model equals the linear one where the teeth
//! never separate, stays bounded where the linear one is parametrically unstable, hits the
//! back flanks under a reversed torque, closes the energy balance with impacts, and refuses
//! bad contact parameters with the key, the value and the rule.

use gearbox::config::{Config, ContactModel, Drive, TorsionBoundary};
use gearbox::dynamics::{run, ContactState, RunOptions, Simulation};
use gearbox::error::Error;
use gearbox::gearbox::Gearbox;

fn both(c: &mut Config, m: ContactModel) {
    c.mesh.stage1.contact = m;
    c.mesh.stage2.contact = m;
}

/// The paper's operating point (500 rpm, 100 N m, output end held): the teeth never
/// separate, so the default backlash model gives the linear model's numbers.
#[test]
fn paper_operating_point_is_the_linear_model_to_1e_9() {
    let mut c = Config::default();
    assert_eq!(c.mesh.stage1.contact, ContactModel::Backlash, "default");
    c.simulation.duration_s = 0.15;
    c.simulation.discard_s = 0.05;
    let g = Gearbox::new(&c).unwrap();
    let mut nl = Simulation::new(&g).unwrap();
    both(&mut c, ContactModel::Linear);
    let g = Gearbox::new(&c).unwrap();
    let mut lin = Simulation::new(&g).unwrap();
    let mut worst = 0.0_f64;
    for _ in 0..15_000 {
        nl.step().unwrap();
        lin.step().unwrap();
        for i in 0..2 {
            let (a, b) = (nl.outputs().mesh_force_n[i], lin.outputs().mesh_force_n[i]);
            worst = worst.max((a - b).abs() / b.abs().max(1.0));
            assert_eq!(nl.outputs().contact_state[i], ContactState::Drive);
        }
    }
    assert!(worst <= 1e-9, "max relative difference {worst:e}");
    let st = nl.contact_statistics();
    assert_eq!(st[0].separations + st[1].separations, 0);
}

/// 5090 rpm, where 2 f_m1 meets the 5959 Hz mode: the linear model grows without bound and
/// stops with an error naming the stage, the speed and the cause; with backlash the teeth
/// separate and the forces stay a few times the static ones.
#[test]
fn parametric_instability_is_an_error_in_linear_and_bounded_with_backlash() {
    let mut c = Config::default();
    c.load.input_speed_rpm = 5090.0;
    c.simulation.duration_s = 0.4;
    c.simulation.discard_s = 0.1;
    c.simulation.time_step_s = 5e-6;
    let mut lin = c.clone();
    both(&mut lin, ContactModel::Linear);
    let g = Gearbox::new(&lin).unwrap();
    let e = run(&g, &RunOptions::from_config(&g), None).unwrap_err();
    assert!(matches!(e, Error::Unbounded(_)), "{e}");
    let m = e.to_string();
    assert!(
        m.contains("5090.0 rpm") && m.contains("stage") && m.contains("parametrically unstable"),
        "{m}"
    );
    let g = Gearbox::new(&c).unwrap();
    let r = run(&g, &RunOptions::from_config(&g), None).unwrap();
    for s in &r.stages {
        eprintln!(
            "{}: max {:.1} N, static {:.1} N, {:?}",
            s.name, s.mesh_force_n.max, s.static_force_n, s.contact
        );
        assert!(
            s.mesh_force_n.max < 5.0 * s.static_force_n,
            "{}: {}",
            s.name,
            s.mesh_force_n.max
        );
        assert!(
            s.mesh_force_n.min >= 0.0,
            "no tension, no back flank at 100 N m"
        );
        assert!(
            s.contact.separations > 100 && s.contact.separation_fraction > 0.02,
            "{:?}",
            s.contact
        );
        assert!(s.contact.first_separation_s.is_some());
        assert!(s.contact.max_impact_speed_m_s > 0.0 && s.contact.max_impact_speed_m_s < 5.0);
    }
}

/// The automatic time step (`simulation.time_step_s = 0`) gives maxima and impact counts that move by less
/// than 1 % when it is halved: at 500 rpm, where every stiffness jump rings the mesh-coupled
/// modes near 8 kHz, and at 5090 rpm, where stage 1 separates and hits its drive flanks
/// every mesh cycle: the command line's default system (input end held at the speed); and at
/// 500 rpm the paper's system (output end held), whose lateral mesh-coupled modes near 10 kHz
/// need the finer ceiling of 2.5e-6 s (halving 5e-6 s moves its stage-1 maximum over
/// 0.2-1.2 s by 1.1 %).
#[test]
fn automatic_time_step_converges_to_one_percent() {
    for (rpm, torsion, auto_dt) in [
        (500.0, TorsionBoundary::InputHeld, 5e-6),
        (5090.0, TorsionBoundary::InputHeld, 2.5e-6),
        (500.0, TorsionBoundary::OutputHeld, 2.5e-6),
    ] {
        let mut c = Config::default();
        c.simulation.time_step_s = 0.0;
        c.boundary.torsion = torsion;
        c.load.input_speed_rpm = rpm;
        c.simulation.duration_s = 0.6;
        c.simulation.discard_s = 0.3;
        let g = Gearbox::new(&c).unwrap();
        assert_eq!(
            g.config.simulation.time_step_s, auto_dt,
            "{rpm} rpm {torsion:?}"
        );
        let coarse = run(&g, &RunOptions::from_config(&g), None).unwrap();
        let mut h = g.config.clone();
        h.simulation.time_step_s = auto_dt / 2.0;
        let g = Gearbox::new(&h).unwrap();
        let fine = run(&g, &RunOptions::from_config(&g), None).unwrap();
        for (a, b) in coarse.stages.iter().zip(&fine.stages) {
            let change = b.mesh_force_n.max / a.mesh_force_n.max - 1.0;
            let impacts = |s: &gearbox::dynamics::run::StageResult| {
                (s.contact.drive_impacts + s.contact.back_impacts) as f64
            };
            eprintln!(
                "{rpm} rpm {torsion:?} {}: max {:.2} / {:.2} N ({:+.3} %), impacts {} / {}",
                a.name,
                a.mesh_force_n.max,
                b.mesh_force_n.max,
                100.0 * change,
                impacts(a),
                impacts(b)
            );
            assert!(
                change.abs() <= 0.01,
                "{rpm} rpm {torsion:?} {}: {change:e}",
                a.name
            );
            assert!(
                a.mesh_force_n.min >= 0.0,
                "teeth only push: {}",
                a.mesh_force_n.min
            );
            if impacts(a) >= 100.0 {
                let d = impacts(b) / impacts(a) - 1.0;
                assert!(d.abs() <= 0.01, "{rpm} rpm {} impacts: {d:e}", a.name);
            }
        }
        if rpm > 5000.0 {
            assert!(impacts_of(&coarse) > 500, "stage 1 separates every cycle");
        }
    }
}

fn impacts_of(r: &gearbox::dynamics::RunResult) -> u64 {
    r.stages
        .iter()
        .map(|s| s.contact.drive_impacts + s.contact.back_impacts)
        .sum()
}

/// A reversed load torque on a light, free-running train: the drive flanks open, the
/// teeth cross the backlash and settle on the back flanks (negative mesh forces).
#[test]
fn reversed_torque_crosses_the_backlash_to_the_back_flanks() {
    let mut c = Config::default();
    c.boundary.torsion = TorsionBoundary::Inertias;
    c.simulation.drive = Drive::Torque;
    let g = Gearbox::new(&c).unwrap();
    let mut s = Simulation::new(&g).unwrap();
    s.disable_energy_accounting();
    let t_in = s.outputs().input_torque_n_m;
    assert!(s.outputs().contact_state == [ContactState::Drive; 2]);
    // brake: the drive torque reverses, the load keeps pulling the other way
    s.set_input_torque(-t_in);
    s.set_load_torque(-100.0);
    for _ in 0..200 {
        s.advance(1e-3).unwrap();
    }
    let o = s.outputs();
    let st = s.contact_statistics();
    eprintln!("{o:?}\n{st:?}");
    assert_eq!(o.contact_state, [ContactState::Back; 2]);
    assert!(o.mesh_force_n[0] < 0.0 && o.mesh_force_n[1] < 0.0);
    assert!(st[0].back_impacts >= 1 && st[1].back_impacts >= 1);
    assert!(st[0].separations >= 1);
}

/// Torque drive with impacts on both flanks (light load, large TE, small backlash): the
/// discrete energy balance closes as without contact.
#[test]
fn energy_balance_closes_with_impacts() {
    let mut c = Config::default();
    c.boundary.torsion = TorsionBoundary::Inertias;
    c.simulation.drive = Drive::Torque;
    c.load.output_torque_n_m = 2.0;
    c.mesh.stage1.te_amplitudes_m = vec![30e-6];
    c.mesh.stage1.backlash_m = 5e-6;
    let g = Gearbox::new(&c).unwrap();
    let mut s = Simulation::new(&g).unwrap();
    let e0 = *s.energies();
    for _ in 0..100 {
        s.advance(1e-3).unwrap();
    }
    let e = *s.energies();
    let st = s.contact_statistics();
    assert!(st[0].back_impacts > 5 && st[0].drive_impacts > 5, "{st:?}");
    let r = e.input_j - e.output_j - e.damping_j + e.excitation_j
        - (e.kinetic_j + e.potential_j - e0.kinetic_j - e0.potential_j);
    let scale = e.input_j.abs() + e.excitation_j.abs() + e.damping_j.abs();
    eprintln!("{e:?} residual {r:e} J of {scale} J");
    assert!(e.damping_j > 0.0);
    assert!(r.abs() < 1e-8 * scale, "residual {r:e} J");
}

#[test]
fn bad_contact_parameters_name_the_key_value_and_rule() {
    for (set, key) in [
        (-1e-5, "mesh.stage1.backlash_m"),
        (f64::INFINITY, "mesh.stage1.backlash_m"),
    ] {
        let mut c = Config::default();
        c.mesh.stage1.backlash_m = set;
        let e = Gearbox::new(&c)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_else(|| c.validate().unwrap_err().to_string());
        assert!(e.contains(key) && e.contains(">= 0"), "{e}");
    }
    let mut c = Config::default();
    c.mesh.stage2.back_flank_stiffness_ratio = 0.0;
    let e = c.validate().unwrap_err().to_string();
    assert!(
        e.contains("mesh.stage2.back_flank_stiffness_ratio") && e.contains("> 0"),
        "{e}"
    );
    let e = Config::from_toml_str("[mesh.stage1]\ncontact = \"double\"\n", "test.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("contact") && e.contains("double") && e.contains("backlash"),
        "{e}"
    );
}
