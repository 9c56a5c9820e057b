//! The gearbox FMU's tunable parameters through its exported C functions, in process, called
//! through the framework's driver ([`Session`]), every check through FMI 2.0 and FMI 3.0 from
//! the same test code: a change acts from the next step, fixed parameters stay refused, bad
//! values are refused and change nothing, FMU states restore the values they were saved with,
//! and a change at a communication point equals the CLI's scheduled run bit for bit.
//! Short runs (tens of communication steps): the debug build steps slowly.

use gearbox::fmi::types::Status;

#[path = "support/fmu_runs.rs"]
mod fmu_runs;
#[path = "support/in_process.rs"]
mod in_process;

use fmu_runs::{
    deserialize, expect_error, free_state, run, serialize, set_state, take_state, through_both,
};
use in_process::{initialised, session, ByName};

/// The tunable parameters a test changes, with a new value each (all inside their rules).
const TUNED: [(&str, f64); 7] = [
    ("stage1.te.amplitude[1]", 5e-6),
    ("stage2.te.phase[1]", 30.0),
    ("stage1.mesh.dampingRatio", 0.05),
    ("stage2.mesh.backlash", 5e-5),
    ("bearing.fluctuation", 2e7),
    ("damping.zeta1", 0.04),
    ("damping.zeta2", 0.03),
];

#[test]
fn tunable_parameters_apply_from_the_next_step_fixed_ones_stay_refused() {
    through_both(|standard| {
        let (mut a, mut b) = (initialised(standard, "a"), initialised(standard, "b"));
        assert_eq!(run(&mut a, 0.0, 1e-3, 3), run(&mut b, 0.0, 1e-3, 3));
        let before = a.get("stage1.meshForce");
        for (name, x) in TUNED {
            assert_eq!(a.set(name, x), Status::OK, "{name}: {}", a.last_log());
            assert_eq!(a.get(name), x, "{name} reads back");
        }
        assert_eq!(
            a.get("stage1.meshForce").to_bits(),
            before.to_bits(),
            "nothing changes before the next step"
        );
        // fixed parameters are still refused, naming the variable and the rule
        expect_error(
            a.set("stage1.mesh.stiffness", 2e8),
            &a,
            "stage1.mesh.stiffness",
        );
        assert!(a.last_log().contains("fixed parameter"), "{}", a.last_log());
        expect_error(
            a.set_str("damping.mode", "coefficients"),
            &a,
            "fixed parameter",
        );
        let (ta, tb) = (run(&mut a, 3e-3, 1e-3, 5), run(&mut b, 3e-3, 1e-3, 5));
        assert_ne!(ta[0], tb[0], "the change acts from the first step after it");
        // each tunable alone changes the response (none is ignored); the backlash acts where
        // the back flanks carry the load (reversed load torque)
        for (name, x) in TUNED {
            let (mut c, mut d) = (session(standard, "c"), session(standard, "d"));
            if name.ends_with("backlash") {
                for f in [&mut c, &mut d] {
                    assert_eq!(f.set("output.loadTorque", -100.0), Status::OK);
                }
            }
            c.init();
            d.init();
            run(&mut c, 0.0, 1e-3, 2);
            run(&mut d, 0.0, 1e-3, 2);
            assert_eq!(c.set(name, x), Status::OK, "{name}: {}", c.last_log());
            assert_ne!(
                run(&mut c, 2e-3, 1e-3, 3),
                run(&mut d, 2e-3, 1e-3, 3),
                "{name} had no effect"
            );
        }
    });
}

#[test]
fn bad_tunable_values_are_refused_and_the_run_continues_as_without_them() {
    through_both(|standard| {
        let (mut a, mut b) = (initialised(standard, "a"), initialised(standard, "b"));
        run(&mut a, 0.0, 1e-3, 3);
        run(&mut b, 0.0, 1e-3, 3);
        expect_error(
            a.set("stage1.mesh.backlash", -1e-6),
            &a,
            "stage1.mesh.backlash",
        );
        assert!(a.last_log().contains("below min = 0"), "{}", a.last_log());
        expect_error(
            a.set("stage1.mesh.dampingRatio", f64::NAN),
            &a,
            "dampingRatio",
        );
        expect_error(a.set("damping.zeta2", f64::INFINITY), &a, "damping.zeta2");
        expect_error(
            a.set("bearing.fluctuation", 9e8),
            &a,
            "bearing.fluctuation = 900000000",
        );
        assert!(
            a.last_log().contains("bearing.fluctuation_n_per_m"),
            "{}",
            a.last_log()
        );
        // f2 below f1 makes the Rayleigh pair meaningless: the configuration rule names it
        expect_error(a.set("damping.f2", 50.0), &a, "damping.f2");
        assert_eq!(
            a.get("stage1.mesh.backlash"),
            gearbox::fmu::table::STAGE1_BACKLASH_M
        );
        assert_eq!(a.get("damping.f2"), 5000.0);
        assert_eq!(
            run(&mut a, 3e-3, 1e-3, 5),
            run(&mut b, 3e-3, 1e-3, 5),
            "the refused sets changed nothing"
        );
    });
}

#[test]
fn fmu_state_restores_the_tunable_values_it_was_saved_with() {
    through_both(|standard| {
        let mut a = initialised(standard, "a");
        run(&mut a, 0.0, 1e-3, 2);
        for (name, x) in TUNED {
            assert_eq!(a.set(name, x), Status::OK, "{name}: {}", a.last_log());
        }
        run(&mut a, 2e-3, 1e-3, 2);
        // saved with the tuned values applied and one more set not yet applied
        assert_eq!(a.set("stage1.te.amplitude[2]", 1e-6), Status::OK);
        let s = take_state(&mut a);
        let bytes = serialize(&mut a, s);
        let tail = run(&mut a, 4e-3, 1e-3, 4);
        // other values after the state was taken
        assert_eq!(a.set("stage1.te.amplitude[1]", 1e-6), Status::OK);
        assert_eq!(a.set("damping.zeta1", 0.1), Status::OK);
        assert_ne!(run(&mut a, 8e-3, 1e-3, 2)[1], tail[1]);
        set_state(&mut a, s);
        assert_eq!(a.get("stage1.te.amplitude[1]"), 5e-6);
        assert_eq!(a.get("damping.zeta1"), 0.04);
        assert_eq!(run(&mut a, 4e-3, 1e-3, 4), tail, "restored in place");
        let mut b = session(standard, "b");
        let (st, s2) = deserialize(&mut b, &bytes);
        assert_eq!(st, Status::OK, "{}", b.last_log());
        set_state(&mut b, s2);
        assert_eq!(b.get("damping.zeta2"), 0.03);
        assert_eq!(
            run(&mut b, 4e-3, 1e-3, 4),
            tail,
            "restored in another instance"
        );
        free_state(&mut a, s);
        free_state(&mut b, s2);
    });
}

/// The FMU with tunable changes at a communication point equals the CLI's scheduled run
/// (`gearbox simulate --inputs FILE --set-at ...`, the library function it calls) with the
/// same changes, bit for bit.
#[test]
fn a_tunable_change_equals_the_scheduled_cli_run_bit_for_bit() {
    use gearbox::config::{Config, TorsionBoundary};
    use gearbox::dynamics::{run_scheduled_with, InputSchedule, ParameterChange};
    let w = gearbox::fmu::table::DEFAULT_SPEED_RAD_S;
    let (h, n, k1) = (1e-3, 12, 5);
    let mut c = Config::default();
    c.boundary.torsion = TorsionBoundary::InputHeld;
    c.simulation.discard_s = 0.0;
    let schedule = InputSchedule::parse(
        &format!("time,input.speed,output.loadTorque\n0,{w:?},100\n"),
        "in.csv",
    )
    .unwrap();
    schedule.apply_initial(&mut c);
    let g = gearbox::gearbox::Gearbox::new(&c).unwrap();
    let t1 = k1 as f64 * h;
    let changes: Vec<ParameterChange> = [
        "stage1.te.amplitude[1]=5e-6",
        "damping.zeta2=0.05",
        "stage2.mesh.dampingRatio=0.03",
    ]
    .iter()
    .map(|s| ParameterChange::parse(&format!("{t1}:{s}")).unwrap())
    .collect();
    let r = run_scheduled_with(&g, &schedule, &changes, h, n as f64 * h, None).unwrap();
    let cli = &r.histories.mesh_force_n;
    let plain = run_scheduled_with(&g, &schedule, &[], h, n as f64 * h, None).unwrap();
    assert_ne!(
        plain.histories.mesh_force_n[0][k1 + 1],
        cli[0][k1 + 1],
        "the change made a difference"
    );
    through_both(|standard| {
        let mut f = initialised(standard, "gearbox");
        let mut fmu = vec![[f.get("stage1.meshForce"), f.get("stage2.meshForce")]];
        for k in 0..n {
            let t = k as f64 * h;
            if k == k1 {
                for (name, x) in [
                    ("stage1.te.amplitude[1]", 5e-6),
                    ("damping.zeta2", 0.05),
                    ("stage2.mesh.dampingRatio", 0.03),
                ] {
                    assert_eq!(f.set(name, x), Status::OK, "{}", f.last_log());
                }
            }
            assert_eq!(f.do_step(t, h), Status::OK, "{}", f.last_log());
            fmu.push([f.get("stage1.meshForce"), f.get("stage2.meshForce")]);
        }
        assert_eq!(cli[0].len(), fmu.len());
        for (k, x) in fmu.iter().enumerate() {
            for s in 0..2 {
                assert_eq!(
                    x[s].to_bits(),
                    cli[s][k].to_bits(),
                    "stage {} at t = {} s: FMU {} N, CLI {} N",
                    s + 1,
                    k as f64 * h,
                    x[s],
                    cli[s][k]
                );
            }
        }
    });
}
