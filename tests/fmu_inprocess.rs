//! The gearbox FMU through its exported C functions, in process (`gearbox::fmu::exports`, the
//! same functions the cdylib exports), called through the framework's driver ([`Session`]),
//! every check through FMI 2.0 and FMI 3.0 from the same test code: the paper's operating
//! point, parameters onto the configuration and their refusals, call sequences outside the
//! state table, reset, FMU states, two instances, other threads, communication step sizes, the
//! torque drive. The tunable parameters are in `tests/fmu_tunables.rs`.
//! Short runs (tens of communication steps): the debug build steps slowly.

use gearbox::fmi::description::Standard;
use gearbox::fmi::host::Session;
use gearbox::fmi::types::Status;
use gearbox::fmi::VarType;

#[path = "support/fmu_runs.rs"]
mod fmu_runs;
#[path = "support/in_process.rs"]
mod in_process;

use fmu_runs::{
    deserialize, expect_error, free_state, run, serialize, set_state, step_through, take_state,
    through_both,
};
use in_process::{initialised, session, skip_unless_paper, ByName};

#[test]
fn paper_operating_point_runs_in_speed_drive() {
    if skip_unless_paper(
        "the paper's operating point",
        "it holds the paper's ratio, base radius and bearing numbering",
    ) {
        return;
    }
    through_both(|standard| {
        let mut f = initialised(standard, "gearbox");
        let w = f.get("input.speed");
        assert!(
            (w * 30.0 / std::f64::consts::PI - 500.0).abs() < 1e-9,
            "500 rpm start"
        );
        step_through(&mut f, 0..20, 1e-3);
        let ratio = 90.0 / 36.0 * 100.0 / 29.0;
        assert!((f.get("shaft.input.speed") - w).abs() < 0.05 * w);
        assert!((f.get("shaft.output.speed") - w / ratio).abs() < 0.05 * w / ratio);
        // Quasi-static level: input torque ~ 100 N m / ratio, mesh forces compressive, of the
        // order of the static ones (torque / base radius).
        let tin = f.get("drive.inputTorque");
        assert!(
            (tin - 100.0 / ratio).abs() < 0.5 * 100.0 / ratio,
            "input torque {tin}"
        );
        let rb1 = 0.5 * 1.5e-3 * 36.0 * 20f64.to_radians().cos();
        let f1 = f.get("stage1.meshForce");
        assert!(
            f1 > 0.3 * tin / rb1 && f1 < 3.0 * tin / rb1,
            "stage 1 force {f1}"
        );
        assert!(f.get("stage2.meshForce") > f1, "stage 2 carries more force");
        assert!(f.get("stage1.meshStiffness") > 1e8);
        assert!(!f.get_bool("mesh.contactLoss"));
        let b = f
            .get("bearing[1].force.y")
            .hypot(f.get("bearing[1].force.z"));
        assert!(b > 0.0 && b.is_finite());
    });
}

#[test]
fn parameters_are_fixed_after_initialisation_and_named_in_errors() {
    let stiffness = format!("{}.mesh.stiffness", in_process::mesh(0));
    let elements = in_process::params_named(VarType::Integer, "shaft.", ".elements")[0];
    let force = in_process::mesh_force(0).expect("a mesh");
    through_both(|standard| {
        let mut f = session(standard, "gearbox");
        assert_eq!(f.set(&stiffness, 3e8), Status::OK);
        f.init();
        expect_error(f.set(&stiffness, 2e8), &f, "fixed parameter");
        expect_error(f.set_int(elements, 10), &f, "fixed parameter");
        expect_error(f.set_int("drive", 2), &f, "fixed parameter");
        assert_eq!(f.get(&stiffness), 3e8, "unchanged");
        assert_eq!(
            f.set("output.loadTorque", 80.0),
            Status::OK,
            "inputs stay settable"
        );
        // An output can never be set.
        expect_error(f.set(force, 1.0), &f, "output");
    });
}

#[test]
fn invalid_configuration_fails_initialisation_naming_variable_value_and_rule() {
    let length = in_process::first_real("shaft.", ".length");
    // the paper's two-stage phase angle has a min; a system file's meshes have no such row
    let phase = !skip_unless_paper(
        "mesh.phaseAngle below its min",
        "a row of the paper's layout only",
    );
    through_both(|standard| {
        let mut f = session(standard, "gearbox");
        assert_eq!(f.set(length, 0.0), Status::OK, "min is inclusive");
        assert_eq!(f.enter_initialization(0.0, None), Status::OK);
        expect_error(f.exit_initialization(), &f, &format!("{length} = 0"));
        assert!(f.last_log().contains("> 0"), "{}", f.last_log());

        let mut f = session(standard, "gearbox");
        if phase {
            expect_error(f.set("mesh.phaseAngle", 10.0), &f, "below min");
        }
        assert_eq!(f.set_str("boundary.torsion", "output_held"), Status::OK);
        assert_eq!(f.enter_initialization(0.0, None), Status::OK);
        expect_error(
            f.exit_initialization(),
            &f,
            "boundary.torsion = \"output_held\"",
        );

        // the drive's Integer code outside 1 = speed, 2 = torque: refused by the setter
        let mut f = session(standard, "gearbox");
        expect_error(f.set_int("drive", 3), &f, "above max = 2");
        expect_error(f.set_int("drive", 0), &f, "below min = 1");
        assert_eq!(f.set_int("drive", 1), Status::OK);
    });
}

#[test]
fn call_sequences_outside_the_state_table_are_refused() {
    through_both(|standard| {
        let mut f = session(standard, "gearbox");
        expect_error(f.do_step(0.0, 1e-3), &f, "illegal call sequence");
        assert_eq!(f.enter_initialization(0.0, None), Status::OK);
        expect_error(f.do_step(0.0, 1e-3), &f, "illegal call sequence");
        assert_eq!(f.exit_initialization(), Status::OK);
        expect_error(f.do_step(0.5, 1e-3), &f, "does not match the FMU time");
        assert_eq!(f.do_step(0.0, 1e-3), Status::OK, "refusals change nothing");
        expect_error(f.do_step(0.0, 1e-3), &f, "does not match the FMU time");
        expect_error(f.do_step(1e-3, -1.0), &f, "communicationStepSize");
        assert_eq!(f.terminate(), Status::OK);
        expect_error(f.do_step(1e-3, 1e-3), &f, "illegal call sequence");
        assert_eq!(f.reset(), Status::OK);
        f.init();
        assert_eq!(
            f.do_step(0.0, 1e-3),
            Status::OK,
            "after reset the clock starts at 0"
        );
    });
}

#[test]
fn wrong_guid_is_refused() {
    through_both(|standard| {
        let token = "{00000000-0000-0000-0000-000000000000}";
        let refused = in_process::api(standard).try_instantiate("gearbox", token, None);
        let log = refused.err().expect("a wrong GUID is refused");
        // FMI 2 calls it the GUID (fmuGUID), FMI 3 the instantiation token
        let (function, argument) = match standard {
            Standard::Fmi2 => ("fmi2Instantiate", "fmuGUID"),
            Standard::Fmi3 => ("fmi3InstantiateCoSimulation", "instantiationToken"),
        };
        let want = format!("{function}: {argument} \"{token}\" does not match");
        assert!(log.iter().any(|l| l.contains(&want)), "{want}: {log:?}");
    });
}

#[test]
fn reset_repeats_the_first_run() {
    // the last mesh's stiffness, set away from its start value
    let meshes = in_process::mesh_forces().len();
    let stiffness = format!("{}.mesh.stiffness", in_process::mesh(meshes - 1));
    let start = in_process::start_real(&stiffness);
    assert_ne!(start, 3e8);
    through_both(|standard| {
        let mut f = session(standard, "gearbox");
        assert_eq!(f.set(&stiffness, 3e8), Status::OK);
        f.init();
        let first = run(&mut f, 0.0, 1e-3, 8);
        assert_eq!(f.reset(), Status::OK);
        expect_error(f.do_step(8e-3, 1e-3), &f, "illegal call sequence");
        assert_eq!(f.enter_initialization(0.0, None), Status::OK);
        assert_eq!(f.get(&stiffness), start, "reset restores start values");
        assert_eq!(f.set(&stiffness, 3e8), Status::OK);
        assert_eq!(f.exit_initialization(), Status::OK);
        assert_eq!(run(&mut f, 0.0, 1e-3, 8), first);
    });
}

#[test]
fn fmu_state_replays_bit_for_bit_in_place_and_serialised() {
    through_both(|standard| {
        let mut a = initialised(standard, "a");
        run(&mut a, 0.0, 1e-3, 3);
        let s = take_state(&mut a);
        let bytes = serialize(&mut a, s);
        let tail = run(&mut a, 3e-3, 1e-3, 5);
        set_state(&mut a, s);
        assert_eq!(run(&mut a, 3e-3, 1e-3, 5), tail, "get/set state replays");

        // Into a fresh instance straight after instantiation (no initialisation).
        let mut b = session(standard, "b");
        let (st, s2) = deserialize(&mut b, &bytes);
        assert_eq!(st, Status::OK, "{}", b.last_log());
        set_state(&mut b, s2);
        assert_eq!(
            run(&mut b, 3e-3, 1e-3, 5),
            tail,
            "serialised state replays in another instance"
        );

        // A damaged state is refused and changes nothing.
        let mut bad = bytes.clone();
        let k = bad.len() / 2;
        bad[k] ^= 0xff;
        let (st, s3) = deserialize(&mut b, &bad);
        assert_eq!(st, Status::Error);
        assert!(s3.is_null(), "no state object for a refused state");
        free_state(&mut a, s);
        free_state(&mut b, s2);
    });
}

#[test]
fn two_instances_and_another_thread_give_identical_results() {
    through_both(|standard| {
        let mut a = initialised(standard, "a");
        let mut b = initialised(standard, "b");
        let mut ra = Vec::new();
        let mut rb = Vec::new();
        for i in 0..6 {
            // interleaved
            ra.extend(run(&mut a, i as f64 * 1e-3, 1e-3, 1));
            rb.extend(run(&mut b, i as f64 * 1e-3, 1e-3, 1));
        }
        assert_eq!(ra, rb);
        // Instantiated here, stepped on a worker thread (as libcosim does).
        let mut c = initialised(standard, "c");
        let rc = std::thread::spawn(move || run(&mut c, 0.0, 1e-3, 6))
            .join()
            .unwrap();
        assert_eq!(rc, ra);
    });
}

#[test]
fn communication_steps_h_and_h_over_2_agree() {
    through_both(|standard| {
        let mut a = initialised(standard, "a");
        let mut b = initialised(standard, "b");
        let h = 2e-3;
        for i in 0..5 {
            let t = i as f64 * h;
            assert_eq!(a.do_step(t, h), Status::OK);
            assert_eq!(b.do_step(t, h / 2.0), Status::OK);
            assert_eq!(b.do_step(t + h / 2.0, h / 2.0), Status::OK);
        }
        let names = in_process::mesh_forces()
            .into_iter()
            .chain(["drive.inputTorque", in_process::last_bearing_force_y()]);
        for name in names {
            let (x, y) = (a.get(name), b.get(name));
            assert!(
                (x - y).abs() <= 1e-8 * x.abs().max(1.0),
                "{name}: {x} vs {y}"
            );
        }
        // A step that is not a multiple of the internal step: integrated exactly to t + h.
        assert_eq!(a.do_step(5.0 * h, 1.234e-4), Status::OK, "{}", a.last_log());
        assert_eq!(
            a.do_step(5.0 * h + 1.234e-4, 1e-3),
            Status::OK,
            "{}",
            a.last_log()
        );
    });
}

#[test]
fn torque_drive_integrates_the_input_speed() {
    through_both(|standard| {
        let mut f = session(standard, "gearbox");
        assert_eq!(f.set_int("drive", 2), Status::OK);
        f.init();
        let w0 = f.get("input.speed");
        step_through(&mut f, 0..10, 1e-3);
        assert_eq!(
            f.get("drive.inputTorque"),
            in_process::start_real("input.torque"),
            "the applied input torque"
        );
        let w = f.get("shaft.input.speed");
        assert!(
            (w - w0).abs() < 0.1 * w0,
            "balanced torques keep about the initial speed: {w}"
        );
        // More input torque (three times the balancing one) accelerates the input shaft.
        let more = 3.0 * in_process::start_real("input.torque");
        assert_eq!(f.set("input.torque", more), Status::OK);
        step_through(&mut f, 10..30, 1e-3);
        assert!(f.get("shaft.input.speed") > w, "accelerates");
    });
}

#[test]
fn eight_instances_on_eight_threads_match_sequential_runs_bit_for_bit() {
    through_both(|standard| {
        // each instance its own operating point (output load torque), created on this thread
        // and stepped concurrently on its own worker thread; then the same runs one after the
        // other
        let torque = |k: usize| 40.0 + 10.0 * k as f64;
        let run_one = |f: &mut Session, k: usize| -> Vec<Vec<u64>> {
            assert_eq!(f.set("output.loadTorque", torque(k)), Status::OK);
            run(f, 0.0, 1e-3, 12)
        };
        let instances: Vec<Session> = (0..8).map(|_| initialised(standard, "gearbox")).collect();
        let concurrent: Vec<Vec<Vec<u64>>> = std::thread::scope(|s| {
            let handles: Vec<_> = instances
                .into_iter()
                .enumerate()
                .map(|(k, mut f)| s.spawn(move || run_one(&mut f, k)))
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for (k, got) in concurrent.iter().enumerate() {
            let mut f = initialised(standard, "gearbox");
            assert_eq!(
                *got,
                run_one(&mut f, k),
                "instance {k}: concurrent and sequential runs differ"
            );
        }
        assert_ne!(
            concurrent[0], concurrent[7],
            "different loads give different results"
        );
    });
}
