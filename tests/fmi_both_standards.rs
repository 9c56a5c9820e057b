//! The gearbox FMU through both ABIs from the same test code, in process (the functions the
//! cdylib exports, called through the framework's driver):
//!
//! - the operating point (the default experiment, 1.2 s in 1 ms steps) gives the same bits
//!   through FMI 2.0 and FMI 3.0: every Real, Integer and Boolean output after every step;
//! - the state table and the argument rules: the same wrong calls answer the standard's error
//!   with a log line naming the function (in that standard's name), the state and the rule,
//!   and change nothing;
//! - FMU states: saved through one ABI, restored in a fresh instance of the other, the run
//!   continues bit for bit (one state format for both);
//! - FMI 3.0 only: every function of an interface the FMU does not have answers fmi3Error with
//!   its rule; `fmi3DoStep` refuses NULL output pointers; getters of types the table does not
//!   use accept no value references and refuse any.

use std::ptr;

use gearbox::fmi::description::Standard;
use gearbox::fmi::host::{Api, Session};
use gearbox::fmi::types::Status;
use gearbox::fmi::VarType;
use gearbox::fmu::exports::*;

#[path = "support/in_process.rs"]
mod in_process;

use in_process::{guid, outputs, resources, vr, STANDARDS};

/// The in-process functions of FMI 2.0 and FMI 3.0.
fn apis() -> [&'static Api; 2] {
    STANDARDS.map(in_process::api)
}

/// Every output after every step of `steps` steps of `h` from the start values, as bits.
fn record(api: &Api, steps: usize, h: f64) -> Vec<u64> {
    let (reals, ints, bools) = (
        outputs(VarType::Real),
        outputs(VarType::Integer),
        outputs(VarType::Boolean),
    );
    let mut s = api.instantiate("op", guid(), resources()).unwrap();
    assert_eq!(s.enter_initialization(0.0, None), Status::OK);
    assert_eq!(s.exit_initialization(), Status::OK);
    let (mut r, mut i, mut b) = (
        vec![0.0; reals.len()],
        vec![0; ints.len()],
        vec![false; bools.len()],
    );
    let mut bits = Vec::with_capacity(steps * (reals.len() + ints.len() + bools.len()));
    for k in 0..steps {
        assert_eq!(s.do_step(k as f64 * h, h), Status::OK, "{}", s.last_log());
        assert_eq!(s.get_reals(&reals, &mut r), Status::OK);
        assert_eq!(s.get_integers(&ints, &mut i), Status::OK);
        assert_eq!(s.get_booleans(&bools, &mut b), Status::OK);
        bits.extend(r.iter().map(|x| x.to_bits()));
        bits.extend(i.iter().map(|&x| x as u64));
        bits.extend(b.iter().map(|&x| u64::from(x)));
    }
    bits
}

#[test]
fn the_operating_point_is_the_same_bits_through_both_abis() {
    let [a2, a3] = apis();
    let (steps, h) = (1200, 1e-3);
    let r2 = record(&a2, steps, h);
    let r3 = record(&a3, steps, h);
    assert_eq!(r2.len(), r3.len());
    let first = r2.iter().zip(&r3).position(|(a, b)| a != b);
    assert_eq!(first, None, "first differing value at index {first:?}");
    assert_eq!(
        r2.len(),
        steps
            * (outputs(VarType::Real).len()
                + outputs(VarType::Integer).len()
                + outputs(VarType::Boolean).len())
    );
}

/// `refused!(session, call, needle)`: the call (evaluated first) failed as [`refused`] says.
macro_rules! refused {
    ($s:ident, $call:expr, $needle:expr $(,)?) => {{
        let status = $call;
        refused(&$s, status, $needle)
    }};
}

/// Asserts that the last call failed with the standard's error and logged `needle`.
fn refused(s: &Session, status: Status, needle: &str) {
    assert_eq!(status, Status::Error, "{needle}");
    let line = s.last_log();
    assert!(line.starts_with("Error [logStatusError] "), "{line}");
    assert!(line.contains(needle), "{line:?} lacks {needle:?}");
}

#[test]
fn wrong_calls_and_bad_arguments_name_function_state_and_rule_in_both_standards() {
    for api in apis() {
        let p = api.standard().prefix();
        let fmi3 = api.standard() == Standard::Fmi3;
        let mut s = api.instantiate("w", guid(), resources()).unwrap();
        let st = vr(in_process::mesh_force(0).expect("a mesh"));
        refused!(
            s,
            s.do_step(0.0, 1e-3),
            &format!("{p}DoStep: illegal call sequence (state: Instantiated)"),
        );
        refused!(
            s,
            s.exit_initialization(),
            &format!("{p}ExitInitializationMode: illegal call sequence (state: Instantiated)"),
        );
        let mut x = [f64::NAN];
        let got = s.get_reals(&[st], &mut x);
        if fmi3 {
            // FMI 3 reads values in Instantiated (the start values)
            assert_eq!(got, Status::OK);
        } else {
            refused(
                &s,
                got,
                "fmi2GetReal: illegal call sequence (state: Instantiated)",
            );
        }
        let speed = vr("input.speed");
        refused!(
            s,
            s.set_reals(&[speed], &[f64::NAN]),
            "to NaN: not a finite number"
        );
        refused!(s, s.set_reals(&[99_999], &[1.0]), "99999");
        refused!(s, s.set_integers(&[speed], &[1]), "not of type Integer");
        refused!(
            s,
            s.enter_initialization(0.0, Some(-1.0)),
            "stopTime must be finite and >= startTime = 0, got -1",
        );
        assert_eq!(s.enter_initialization(0.0, None), Status::OK);
        assert_eq!(s.exit_initialization(), Status::OK);
        let step_state = if fmi3 { "StepMode" } else { "StepComplete" };
        refused!(
            s,
            s.enter_initialization(0.0, None),
            // FMI 2: the session calls fmi2SetupExperiment first
            &format!(
                "{}: illegal call sequence (state: {step_state})",
                if fmi3 {
                    "fmi3EnterInitializationMode"
                } else {
                    "fmi2SetupExperiment"
                }
            ),
        );
        let teeth = vr(in_process::params_named(VarType::Integer, "gear.", ".teeth")[0]);
        refused!(s, s.set_integers(&[teeth], &[20]), "fixed parameter");
        refused!(s, s.do_step(0.5, 1e-3), "does not match the FMU time");
        refused!(
            s,
            s.do_step(0.0, -1e-3),
            "communicationStepSize must be finite and > 0"
        );
        let deserialize = if fmi3 {
            "fmi3DeserializeFMUState"
        } else {
            "fmi2DeSerializeFMUstate"
        };
        refused!(s, s.restore(b"not a state"), deserialize);
        assert_eq!(s.do_step(0.0, 1e-3), Status::OK, "refusals changed nothing");
        assert_eq!(s.terminate(), Status::OK);
        refused!(
            s,
            s.do_step(1e-3, 1e-3),
            &format!("{p}DoStep: illegal call sequence (state: Terminated)"),
        );
        assert_eq!(
            s.get_reals(&[st], &mut x),
            Status::OK,
            "outputs readable when terminated"
        );
        assert_eq!(s.reset(), Status::OK);
        if fmi3 {
            assert_eq!(s.get_strings(&[vr("boundary.torsion")]).unwrap(), ["auto"]);
        }
    }
}

#[test]
fn a_state_saved_through_one_abi_continues_bit_for_bit_through_the_other() {
    let [a2, a3] = apis();
    let f: Vec<u32> = in_process::mesh_forces().into_iter().map(vr).collect();
    for (from, to) in [(&a2, &a3), (&a3, &a2)] {
        let mut s = from.instantiate("a", guid(), resources()).unwrap();
        assert_eq!(s.enter_initialization(0.0, None), Status::OK);
        assert_eq!(s.exit_initialization(), Status::OK);
        for k in 0..5 {
            assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), Status::OK);
        }
        let bytes = s.save().unwrap();
        let mut t = to.instantiate("b", guid(), resources()).unwrap();
        assert_eq!(t.restore(&bytes), Status::OK, "{}", t.last_log());
        let (mut x, mut y) = (vec![0.0; f.len()], vec![0.0; f.len()]);
        for k in 5..10 {
            assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), Status::OK);
            assert_eq!(t.do_step(k as f64 * 1e-3, 1e-3), Status::OK);
            assert_eq!(s.get_reals(&f, &mut x), Status::OK);
            assert_eq!(t.get_reals(&f, &mut y), Status::OK);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
            assert_eq!(bits(&x), bits(&y));
        }
    }
}

#[test]
fn fmi3_functions_of_absent_interfaces_answer_fmi3_error_with_their_rule() {
    let [_, a3] = apis();
    let mut s = a3.instantiate("u", guid(), resources()).unwrap();
    let c = s.raw();
    let null: *mut std::ffi::c_void = ptr::null_mut();
    let mut b = [0u8; 5];
    let mut x = [0.0f64; 2];
    let mut n = 7usize;
    // SAFETY (each call below): the FMI 3.0 functions of this process with valid arguments;
    // the FMU refuses each before reading any pointer but the instance. Each is checked
    // right after it (the log line is the last one).
    macro_rules! check {
        ($call:expr, $needle:expr) => {{
            let status = unsafe { $call };
            refused(&s, status, $needle);
        }};
    }
    check!(
        fmi3EnterEventMode(c),
        "fmi3EnterEventMode: not supported: this FMU has no Event Mode"
    );
    check!(fmi3EnterStepMode(c), "fmi3EnterStepMode: not supported");
    check!(fmi3EnterConfigurationMode(c), "no structural parameters");
    check!(fmi3ExitConfigurationMode(c), "no structural parameters");
    check!(fmi3EvaluateDiscreteStates(c), "no Event Mode");
    check!(
        fmi3UpdateDiscreteStates(
            c, &mut b[0], &mut b[1], &mut b[2], &mut b[3], &mut b[4], &mut x[0],
        ),
        "no Event Mode"
    );
    check!(
        fmi3GetDirectionalDerivative(
            c,
            ptr::null(),
            0,
            ptr::null(),
            0,
            ptr::null(),
            0,
            null.cast(),
            0,
        ),
        "providesDirectionalDerivatives = false"
    );
    check!(
        fmi3GetAdjointDerivative(
            c,
            ptr::null(),
            0,
            ptr::null(),
            0,
            ptr::null(),
            0,
            null.cast(),
            0,
        ),
        "providesAdjointDerivatives = false"
    );
    check!(
        fmi3GetOutputDerivatives(c, ptr::null(), 0, ptr::null(), null.cast(), 0),
        "maxOutputDerivativeOrder = 0"
    );
    check!(
        fmi3GetNumberOfVariableDependencies(c, 0, &mut n),
        "providesPerElementDependencies = false"
    );
    check!(
        fmi3GetShiftDecimal(c, ptr::null(), 0, null.cast()),
        "no clocks"
    );
    check!(
        fmi3SetIntervalDecimal(c, ptr::null(), 0, ptr::null()),
        "no clocks"
    );
    check!(fmi3EnterContinuousTimeMode(c), "model-exchange function");
    check!(fmi3SetTime(c, 0.0), "model-exchange function");
    check!(
        fmi3GetContinuousStates(c, null.cast(), 0),
        "model-exchange function"
    );
    check!(
        fmi3ActivateModelPartition(c, 0, 0.0),
        "scheduled-execution function"
    );
    check!(
        fmi3GetFloat32(c, &5, 1, null.cast(), 1),
        "value reference 5 is not a Float32 variable"
    );
    check!(
        fmi3SetUInt64(c, &5, 1, ptr::null(), 1),
        "this FMU has no UInt64 variables"
    );
    check!(fmi3GetClock(c, &5, 1, null.cast()), "no clocks");
    check!(
        fmi3GetFloat64(c, &vr("input.speed"), 1, x.as_mut_ptr(), 2),
        "nValues = 2 does not equal nValueReferences = 1"
    );
    // SAFETY: as above.
    unsafe {
        assert_eq!(
            fmi3GetFloat32(c, ptr::null(), 0, null.cast(), 0),
            Status::OK
        );
        assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut n), Status::OK);
        assert_eq!(n, 0);
        assert_eq!(fmi3GetNumberOfEventIndicators(c, &mut n), Status::OK);
        assert_eq!(n, 0);
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi3GetVersion()).to_str(),
            Ok("3.0")
        );
    }
    assert_eq!(s.enter_initialization(0.0, None), Status::OK);
    assert_eq!(s.exit_initialization(), Status::OK);
    let (mut ev, mut term) = (9u8, 9u8);
    let mut last = f64::NAN;
    // SAFETY: as above; the NULL `earlyReturn` is refused before the step.
    let st = unsafe {
        fmi3DoStep(
            c,
            0.0,
            1e-3,
            0,
            &mut ev,
            &mut term,
            ptr::null_mut(),
            &mut last,
        )
    };
    refused(&s, st, "fmi3DoStep: earlyReturn is NULL");
    assert!(last.is_nan(), "nothing written");
    assert_eq!(
        s.do_step(0.0, 1e-3),
        Status::OK,
        "the refusal changed nothing"
    );
    let mut t = [f64::NAN];
    assert_eq!(
        s.get_reals(&[gearbox::fmi::xml3::TIME_VR], &mut t),
        Status::OK
    );
    assert_eq!(t[0], 1e-3, "the independent variable time is the FMU time");
    // instantiation: event mode and intermediate variables are refused, other interfaces too
    // SAFETY: valid C strings; no logger (NULL is allowed).
    unsafe {
        let token = std::ffi::CString::new(guid()).unwrap();
        let res = resources().map(|r| std::ffi::CString::new(r).unwrap());
        let res = res.as_ref().map_or(ptr::null(), |r| r.as_ptr());
        // a co-simulation instance without logger, environment and intermediate variables
        let co_simulation = |name: &std::ffi::CStr, event_mode_used: u8, early_return: u8| {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                res,
                0,
                0,
                event_mode_used,
                early_return,
                ptr::null(),
                0,
                null,
                None,
                ptr::null(),
            )
        };
        let i = co_simulation(c"e", 1, 0);
        assert!(i.is_null(), "eventModeUsed = true refused");
        let i = fmi3InstantiateModelExchange(
            c"m".as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            null,
            None,
        );
        assert!(i.is_null(), "no model exchange");
        let i = co_simulation(c"ok", 0, 1);
        assert!(!i.is_null(), "no logger is allowed in FMI 3");
        fmi3FreeInstance(i);
    }
}
