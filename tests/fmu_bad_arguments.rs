//! Bad arguments through the gearbox FMU's exported C functions, in process, through both
//! standards from the same test code (the framework's driver): one table of cases
//! (`tests/support/bad_argument_cases.rs`), each a call (or a parameter value followed by the
//! initialisation that validates it) that must return the standard's error (FMI 2: fmi2Discard
//! for an unknown status kind) with a log line holding every needle of the case: the function
//! (in the standard's name), the FMU variable (its XML name), the value and the rule. After
//! every case the Real outputs are read where the state allows it and must be finite, and the
//! same instance must still work: reset, a good value (`output.loadTorque = 50`),
//! initialisation and a step, all OK with finite outputs.
//!
//! A NULL instance cannot be logged to (there is no instance, so no logger): those cases
//! assert the error and that nothing crashes.
//!
//! The second test drives numerically failing configurations (a diverging Newmark scheme, a
//! singular mass matrix) and checks that the failure is an error whose log line names the
//! cause, never NaN outputs.

use gearbox::fmi::description::Standard;
use gearbox::fmi::machine::Function;
use gearbox::fmi::types::Status;
use gearbox::fmi::VarType;

#[path = "support/bad_argument_cases.rs"]
mod bad_argument_cases;
#[path = "support/fmi_driver.rs"]
mod fmi_driver;

use bad_argument_cases::{cases, init, At};
use fmi_driver::in_process::{self, params_named, vr, STANDARDS};
use fmi_driver::Driver;

/// Reads all Real outputs where the state table allows it (FMI 2 does not in Instantiated).
fn outputs_finite(d: &mut Driver, what: &str) {
    if let Err(e) = d.check_outputs(what) {
        assert!(
            d.standard() == Standard::Fmi2
                && e.contains("fmi2Error")
                && d.log_lines()
                    .last()
                    .unwrap()
                    .contains("state: Instantiated"),
            "{e}"
        );
    }
}

#[test]
fn every_bad_argument_gives_an_error_naming_variable_value_and_rule() {
    for standard in STANDARDS {
        let mut report = Vec::new();
        let mut missing = Vec::new();
        for case in cases(standard) {
            let mut d = Driver::of(standard);
            if case.at == At::Running {
                assert_eq!(init(d.session()), Status::OK);
                assert_eq!(d.session().do_step(0.0, 1e-4), Status::OK);
            }
            let before = d.log_lines().len();
            let st = (case.act)(d.session());
            let lines = d.log_lines();
            let last = lines.last().cloned().unwrap_or_default();
            assert_eq!(
                st,
                case.want,
                "{}: status {} (log: {last})",
                case.name,
                st.name()
            );
            if !case.needles.is_empty() {
                assert!(lines.len() > before, "{}: no log line", case.name);
                for n in &case.needles {
                    if !last.contains(n.as_str()) {
                        missing.push(format!("{}: log line lacks {n:?}: {last}", case.name));
                    }
                }
                assert!(!last.contains("panic"), "{}: {last}", case.name);
            }
            outputs_finite(&mut d, &case.name);
            // the same instance still works
            let s = d.session();
            assert_eq!(s.reset(), Status::OK, "{}: reset", case.name);
            assert_eq!(s.set_reals(&[vr("output.loadTorque")], &[50.0]), Status::OK);
            assert_eq!(
                init(s),
                Status::OK,
                "{}: init after reset: {}",
                case.name,
                s.last_log()
            );
            assert_eq!(
                s.do_step(0.0, 1e-4),
                Status::OK,
                "{}: step after reset",
                case.name
            );
            d.check_outputs("the step after reset").unwrap();
            report.push(format!("{:<70} {:<12} {last}", case.name, st.name()));
        }
        eprintln!(
            "{}: {} cases:\n{}",
            standard.prefix(),
            report.len(),
            report.join("\n")
        );
        assert!(missing.is_empty(), "{}", missing.join("\n"));
        // the paper's table has rows (nodes, ball pass, the phase angle, pitch-error grades)
        // that a system file's items do not: their cases run on the paper's gearbox only
        let least = match (in_process::is_paper(), standard) {
            (true, Standard::Fmi2) => 101,
            (true, Standard::Fmi3) => 108,
            (false, Standard::Fmi2) => 92,
            (false, Standard::Fmi3) => 99,
        };
        assert!(
            report.len() >= least,
            "{standard:?}: {} cases",
            report.len()
        );
    }
}

/// A configuration that fails numerically: its settings, the communication step, and where
/// the failure must show (the exit of initialisation or the n-th step) with which words in
/// the log line.
struct Numerical {
    name: &'static str,
    reals: Vec<(&'static str, f64)>,
    strings: &'static [(&'static str, &'static str)],
    integers: &'static [(&'static str, i32)],
    h: f64,
    fails_at_init: bool,
    /// The log line must hold every word of one of these sets.
    needles: &'static [&'static [&'static str]],
}

#[test]
fn diverging_or_singular_configurations_fail_with_the_cause_not_nan() {
    const TINY: f64 = 1e-300;
    let cases = [
        Numerical {
            name: "a 1 ms time step: fewer than 20 steps per stage-1 mesh period",
            reals: vec![("solver.timeStep", 1e-3)],
            strings: &[],
            integers: &[],
            h: 1e-3,
            fails_at_init: true,
            needles: &[&["solver.timeStep = 0.001", "at least 20 steps per period"]],
        },
        Numerical {
            name: "Newmark beta = 0.05 (conditionally stable) with a 0.15 ms time step",
            reals: vec![("solver.newmarkBeta", 0.05), ("solver.timeStep", 1.5e-4)],
            strings: &[],
            integers: &[],
            h: 1e-3,
            fails_at_init: false,
            needles: &[&["unbounded response", "grew without bound"]],
        },
        Numerical {
            name: "Newmark beta = 0.1 with a 0.1 ms time step",
            reals: vec![("solver.newmarkBeta", 0.1), ("solver.timeStep", 1e-4)],
            strings: &[],
            integers: &[],
            h: 1e-3,
            fails_at_init: false,
            needles: &[&["unbounded response", "grew without bound"]],
        },
        Numerical {
            name: "no mass: shaft density and gear masses and inertias 1e-300",
            // every shaft's density, every gear's mass and polar inertia
            reals: [
                params_named(VarType::Real, "shaft.", ".density"),
                params_named(VarType::Real, "gear.", ".mass"),
                params_named(VarType::Real, "gear.", ".polarInertia"),
            ]
            .concat()
            .into_iter()
            .map(|n| (n, TINY))
            // at 1e-5 s, set: at the default 5e-6 s the effective matrix's Cholesky
            // factorisation fails first ("not positive definite", also named)
            .chain([("solver.timeStep", 1e-5)])
            .collect(),
            strings: &[],
            integers: &[],
            h: 1e-3,
            // the stepper's start-up solve for a0 (M a0 = f - C v0 - K q0) already sees it
            fails_at_init: true,
            // (a system of more elements may find the effective matrix not positive definite
            // first, also at 1e-5 s)
            needles: &[
                &["initial acceleration", "not finite"],
                &["not positive definite"],
            ],
        },
        Numerical {
            name: "free torsion, torque drive, 1e9 N m input torque against 100 N m",
            reals: vec![("input.torque", 1e9)],
            strings: &[("boundary.torsion", "free")],
            integers: &[("drive", 2)],
            h: 1e-3,
            fails_at_init: false,
            needles: &[&["unbounded response", "grew without bound"]],
        },
        Numerical {
            name: "load torque 1e300 N m: the static start is absurd",
            reals: vec![("output.loadTorque", 1e300)],
            strings: &[],
            integers: &[],
            h: 1e-3,
            fails_at_init: true,
            needles: &[&["initial (static) state is not usable", "absurd"]],
        },
        Numerical {
            name: "bearing and mesh stiffness 1e300: singular effective matrix",
            // every bearing's and every mesh's stiffness
            reals: params_named(VarType::Real, "bearing.", ".stiffness")
                .into_iter()
                .chain(params_named(VarType::Real, "", ".mesh.stiffness"))
                .map(|n| (n, 1e300))
                .collect(),
            strings: &[],
            integers: &[],
            h: 1e-3,
            fails_at_init: true,
            needles: &[&["singular"]],
        },
    ];
    for standard in STANDARDS {
        let failed_state = match standard {
            Standard::Fmi2 => "(instance is now in state Error)",
            Standard::Fmi3 => "(instance is now in state Terminated (after an error))",
        };
        for case in &cases {
            let mut d = Driver::of(standard);
            let s = d.session();
            for (n, v) in case.strings {
                assert_eq!(s.set_strings(&[vr(n)], &[*v]), Status::OK, "{n}");
            }
            for (n, i) in case.integers {
                assert_eq!(s.set_integers(&[vr(n)], &[*i]), Status::OK, "{n}");
            }
            for (n, x) in &case.reals {
                assert_eq!(s.set_reals(&[vr(n)], &[*x]), Status::OK, "{n}");
            }
            let st = init(s);
            let mut failed_step = None;
            let where_ = if case.fails_at_init {
                assert_eq!(st, Status::Error, "{}: init", case.name);
                Function::ExitInitializationMode.name_in(standard)
            } else {
                assert_eq!(st, Status::OK, "{}: init {}", case.name, s.last_log());
                d.check_outputs("initialisation").unwrap();
                let mut t = 0.0;
                for k in 0..2000 {
                    let st = d.session().do_step(t, case.h);
                    if st != Status::OK {
                        assert_eq!(st, Status::Error, "{}", case.name);
                        failed_step = Some(k);
                        break;
                    }
                    t += case.h;
                    // every successful step has finite outputs
                    d.check_outputs("a step").unwrap();
                }
                assert!(
                    failed_step.is_some(),
                    "{}: 2000 steps without a failure",
                    case.name
                );
                Function::DoStep.name_in(standard)
            };
            let last = d.log_lines().last().cloned().unwrap_or_default();
            assert!(
                case.needles
                    .iter()
                    .any(|set| set.iter().all(|n| last.contains(n))),
                "{}: log lacks each of {:?}: {last}",
                case.name,
                case.needles
            );
            for n in [where_, failed_state] {
                assert!(last.contains(n), "{}: log lacks {n:?}: {last}", case.name);
            }
            // outputs are never NaN: after a failed step they are those of the last good point
            d.check_outputs("the failure").unwrap();
            let s = d.session();
            assert_eq!(s.reset(), Status::OK);
            assert_eq!(init(s), Status::OK, "{}: init after reset", case.name);
            assert_eq!(s.do_step(0.0, 1e-3), Status::OK);
            d.check_outputs("the step after reset").unwrap();
            eprintln!(
                "{} {}: fails at {}: {last}",
                standard.prefix(),
                case.name,
                match failed_step {
                    None => "initialisation".to_string(),
                    Some(k) => format!("step {} (t = {} s)", k + 1, (k + 1) as f64 * case.h),
                }
            );
        }
    }
}
