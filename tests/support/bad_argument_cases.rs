//! The bad-argument cases of `tests/fmu_bad_arguments.rs`, one list for both standards: each
//! call goes through the framework's driver ([`Session`], or the standard's function pointers
//! where a case needs an argument the session does not pass), each needle names the function
//! in the standard's own words ([`Function::name_in`]). A few cases exist in one standard only:
//! the FMI 2 status queries; the FMI 3 `nValues` count, the output pointers of `fmi3DoStep`,
//! the types the FMU has no variables of, clocks.

use std::ptr;

use gearbox::fmi::description::Standard;
use gearbox::fmi::host::{Fns, Session};
use gearbox::fmi::machine::Function;
use gearbox::fmi::types::*;
use gearbox::fmi::VarType;

use super::fmi_driver::{self, in_process, in_process::vr, Driver};

#[path = "bad_parameter_cases.rs"]
mod parameters;

pub type Sess = Session<'static>;

/// Initialisation with the start time 0 (FMI 2: setup, enter; FMI 3: enter), then its exit.
pub fn init(s: &mut Sess) -> Status {
    match s.enter_initialization(0.0, None) {
        Status::OK => s.exit_initialization(),
        st => st,
    }
}

/// The experiment alone: FMI 2 `fmi2SetupExperiment`, FMI 3 `fmi3EnterInitializationMode`
/// (which takes it).
fn experiment(s: &mut Sess, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
    let (td, tol) = (tolerance.is_some(), tolerance.unwrap_or(0.0));
    let (sd, end) = (stop.is_some(), stop.unwrap_or(0.0));
    // SAFETY: a live instance.
    unsafe {
        match s.fns() {
            Fns::Fmi2(f) => (f.setup)(s.raw(), td.into(), tol, start, sd.into(), end),
            Fns::Fmi3(f) => (f.enter)(s.raw(), td.into(), tol, start, sd.into(), end),
        }
    }
}

/// Where a case starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum At {
    /// Just instantiated.
    Instantiated,
    /// Initialised and one step of 1e-4 s taken (time 1e-4 s).
    Running,
}

/// A parameter value: set it, then initialise (the value is checked by the setter against the
/// table's min/max, or by the exit of initialisation against the model's rules).
#[derive(Clone, Debug)]
pub enum P {
    R(f64),
    I(i32),
    S(&'static str),
}

pub struct Case {
    pub name: String,
    pub at: At,
    pub act: Box<dyn Fn(&mut Sess) -> Status>,
    pub want: Status,
    /// Substrings of the last log line; empty for NULL-instance cases (no logger).
    pub needles: Vec<String>,
}

fn case(name: &str, at: At, act: impl Fn(&mut Sess) -> Status + 'static, needles: &[&str]) -> Case {
    Case {
        name: name.to_string(),
        at,
        act: Box::new(act),
        want: Status::Error,
        needles: needles.iter().map(|s| s.to_string()).collect(),
    }
}

/// Parameter `var` = `value` (with the other parameters at their start values, plus the
/// `with` settings) must be refused, by the set call or by the initialisation, with a message
/// naming `var`, holding `shown` (the value as printed) and `rule`.
fn param(var: &'static str, value: P, shown: &str, rule: &str, with: &[(&'static str, P)]) -> Case {
    let with: Vec<(&'static str, P)> = with.to_vec();
    let v = value.clone();
    case(
        &format!("parameter {var} = {value:?}"),
        At::Instantiated,
        move |s| {
            for (n, p) in with.iter().chain([(var, v.clone())].iter()) {
                let st = match p {
                    P::R(x) => s.set_reals(&[vr(n)], &[*x]),
                    P::I(i) => s.set_integers(&[vr(n)], &[*i]),
                    P::S(x) => s.set_strings(&[vr(n)], &[*x]),
                };
                if st != Status::OK {
                    return st;
                }
            }
            init(s)
        },
        &[var, shown, rule],
    )
}

/// The serialised FMU state of the instance (get, size, serialise, free).
fn state_bytes(s: &mut Sess) -> Vec<u8> {
    s.save().expect("the FMU state")
}

pub fn cases(standard: Standard) -> Vec<Case> {
    use At::*;
    let fmi3 = standard == Standard::Fmi3;
    let name = |f: Function| f.name_in(standard);
    // the words of the standard: the array arguments are named as in its header
    let (vrs, values) = if fmi3 {
        ("valueReferences[]", "values[]")
    } else {
        ("vr[]", "value[]")
    };
    let mut v = Vec::new();
    // the variables by role, from the instance's own table
    let force_name = in_process::mesh_force(0).expect("a mesh");
    let mesh_force = vr(force_name);
    let integer = in_process::fixed_param(VarType::Integer);
    let boolean = in_process::fixed_param(VarType::Boolean);
    let mass = in_process::first_real("gear.", ".mass");
    let module = in_process::first_real("gear.", ".module");

    // --- NULL instance (no instance: an error, nothing to log to, no crash) -----------------
    for (i, f) in fmi_driver::null_component_functions(standard)
        .iter()
        .enumerate()
    {
        v.push(case(
            &format!("{f}(NULL instance)"),
            Running,
            move |_| {
                let mut d = Driver::of(standard);
                match d.apply(&fmi_driver::Op::NullComponent(i)) {
                    Ok(()) => Status::Error,
                    Err(e) => panic!("{e}"),
                }
            },
            &[],
        ));
    }
    v.push(case(
        &format!(
            "{}(NULL) and {}(NULL instance)",
            if fmi3 {
                "fmi3FreeInstance"
            } else {
                "fmi2FreeInstance"
            },
            name(Function::GetString)
        ),
        Running,
        |s| {
            let r = vr("boundary.torsion");
            let mut p: fmi2String = ptr::null();
            // SAFETY: freeing NULL is a no-op; a NULL instance is refused before any pointer
            // is read.
            unsafe {
                match s.fns() {
                    Fns::Fmi2(f) => {
                        (f.free)(ptr::null_mut());
                        (f.get_string)(ptr::null_mut(), &r, 1, &mut p)
                    }
                    Fns::Fmi3(f) => {
                        (f.free)(ptr::null_mut());
                        (f.get_string)(ptr::null_mut(), &r, 1, &mut p, 1)
                    }
                }
            }
        },
        &[],
    ));

    // --- NULL arrays with n > 0 --------------------------------------------------------------
    let get_real = name(Function::GetReal);
    let vr_null1 = format!("{vrs} is NULL but its length is 1");
    let values_null1 = format!("{values} is NULL but its length is 1");
    v.push(case(
        &format!("{get_real}(vr = NULL, n = 1)"),
        Running,
        |s| s.get_null(VarType::Real, 1, true, false),
        &[get_real, &vr_null1],
    ));
    v.push(case(
        &format!("{get_real}(value = NULL, n = 1)"),
        Running,
        |s| s.get_null(VarType::Real, 1, false, true),
        &[get_real, &values_null1],
    ));
    let set_real = name(Function::SetReal);
    v.push(case(
        &format!("{set_real}(value = NULL, n = 1)"),
        Running,
        |s| s.set_null(VarType::Real, 1, false, true),
        &[set_real, &values_null1],
    ));
    let get_integer = name(Function::GetInteger);
    v.push(case(
        &format!("{get_integer}(vr = NULL, n = 3)"),
        Running,
        |s| s.get_null(VarType::Integer, 3, true, false),
        &[get_integer, &format!("{vrs} is NULL but its length is 3")],
    ));
    let set_string = name(Function::SetString);
    v.push(case(
        &format!("{set_string}(value[0] = NULL)"),
        Instantiated,
        |s| {
            let r = vr("boundary.torsion");
            let p: fmi2String = ptr::null();
            // SAFETY: a live instance; one value reference, one (NULL) string.
            unsafe {
                match s.fns() {
                    Fns::Fmi2(f) => (f.set_string)(s.raw(), &r, 1, &p),
                    Fns::Fmi3(f) => (f.set_string)(s.raw(), &r, 1, &p, 1),
                }
            }
        },
        &[
            set_string,
            if fmi3 {
                "values[0] is NULL"
            } else {
                "value[0] is NULL"
            },
        ],
    ));
    let logging = name(Function::SetDebugLogging);
    v.push(case(
        &format!("{logging}(categories = NULL, n = 2)"),
        Running,
        |s| {
            // SAFETY: a live instance; NULL categories are refused.
            unsafe {
                match s.fns() {
                    Fns::Fmi2(f) => (f.set_debug_logging)(s.raw(), 1, 2, ptr::null()),
                    Fns::Fmi3(f) => (f.set_debug_logging)(s.raw(), 1, 2, ptr::null()),
                }
            }
        },
        &[logging, "NULL"],
    ));
    let get_state = name(Function::GetFMUstate);
    v.push(case(
        &format!("{get_state}(state = NULL)"),
        Running,
        |s| {
            // SAFETY: a live instance; the NULL slot is refused.
            unsafe {
                match s.fns() {
                    Fns::Fmi2(f) => (f.get_state)(s.raw(), ptr::null_mut()),
                    Fns::Fmi3(f) => (f.get_state)(s.raw(), ptr::null_mut()),
                }
            }
        },
        &[get_state, "is NULL"],
    ));
    let set_state = name(Function::SetFMUstate);
    v.push(case(
        &format!("{set_state}(NULL)"),
        Running,
        // SAFETY: NULL is refused.
        |s| unsafe { s.set_state(ptr::null_mut()) },
        &[set_state, "is NULL"],
    ));
    let deserialize = name(Function::DeSerializeFMUstate);
    v.push(case(
        &format!("{deserialize}(bytes = NULL, size = 100)"),
        Running,
        |s| {
            let mut st = ptr::null_mut();
            // SAFETY: a live instance; the NULL buffer is refused.
            unsafe {
                match s.fns() {
                    Fns::Fmi2(f) => (f.deserialize)(s.raw(), ptr::null(), 100, &mut st),
                    Fns::Fmi3(f) => (f.deserialize)(s.raw(), ptr::null(), 100, &mut st),
                }
            }
        },
        &[deserialize, "NULL"],
    ));
    if !fmi3 {
        v.push(case(
            "fmi2GetRealStatus(value = NULL)",
            Running,
            |s| {
                let Fns::Fmi2(f) = s.fns() else {
                    unreachable!()
                };
                // SAFETY: a live instance; the NULL output is refused.
                unsafe { (f.get_real_status)(s.raw(), fmi2LastSuccessfulTime, ptr::null_mut()) }
            },
            &["fmi2GetRealStatus", "NULL"],
        ));
    }

    // --- unknown value references and wrong types --------------------------------------------
    v.push(case(
        &format!("{get_real}(vr = 100000)"),
        Running,
        |s| s.get_reals(&[100_000], &mut [0.0]),
        &[get_real, "unknown value reference 100000"],
    ));
    v.push(case(
        &format!("{set_real}(vr = 4294967295)"),
        Running,
        |s| s.set_reals(&[u32::MAX], &[1.0]),
        &[set_real, "unknown value reference 4294967295"],
    ));
    v.push(case(
        &format!("{get_integer} on a Real ({force_name})"),
        Running,
        move |s| s.get_integers(&[mesh_force], &mut [0]),
        &[get_integer, "not of type Integer", force_name],
    ));
    v.push(case(
        &format!("{set_real} on an Integer ({integer})"),
        Instantiated,
        move |s| s.set_reals(&[vr(integer)], &[9.0]),
        &[set_real, "not of type Real", integer],
    ));
    let get_boolean = name(Function::GetBoolean);
    v.push(case(
        &format!("{get_boolean} on a String (boundary.torsion)"),
        Running,
        |s| s.get_booleans(&[vr("boundary.torsion")], &mut [false]),
        &[get_boolean, "not of type Boolean", "boundary.torsion"],
    ));
    let get_string = name(Function::GetString);
    v.push(case(
        &format!("{get_string} on a Boolean ({boolean})"),
        Running,
        move |s| match s.get_strings(&[vr(boolean)]) {
            Ok(_) => Status::OK,
            Err(st) => st,
        },
        &[get_string, "not of type String", boolean],
    ));
    v.push(case(
        &format!("{set_real} on an output ({force_name})"),
        Running,
        move |s| s.set_reals(&[mesh_force], &[1.0]),
        &[set_real, force_name, "cannot set"],
    ));
    v.push(case(
        &format!("{set_real} on a fixed parameter after initialisation ({mass})"),
        Running,
        move |s| s.set_reals(&[vr(mass)], &[1.0]),
        &[
            mass,
            "fixed parameter can only be set before",
            name(Function::ExitInitializationMode),
        ],
    ));

    // --- NaN and infinite inputs ---------------------------------------------------------------
    for (x, shown) in [
        (f64::NAN, "NaN"),
        (f64::INFINITY, "inf"),
        (f64::NEG_INFINITY, "-inf"),
    ] {
        for input in ["output.loadTorque", "input.speed", "input.torque"] {
            v.push(case(
                &format!("{set_real}({input} = {shown})"),
                Running,
                move |s| s.set_reals(&[vr(input)], &[x]),
                &[input, &format!("to {shown}"), "not a finite number"],
            ));
        }
        v.push(case(
            &format!("{set_real}(parameter {module} = {shown})"),
            Instantiated,
            move |s| s.set_reals(&[vr(module)], &[x]),
            &[module, shown, "not a finite number"],
        ));
    }

    // --- step sizes and communication points ---------------------------------------------------
    let do_step = name(Function::DoStep);
    for (h, shown) in [
        (0.0, "got 0"),
        (-1e-3, "got -0.001"),
        (f64::NAN, "got NaN"),
        (f64::INFINITY, "got inf"),
    ] {
        v.push(case(
            &format!("{do_step}(h = {h})"),
            Running,
            move |s| s.do_step(1e-4, h),
            &[do_step, "communicationStepSize", "> 0", shown],
        ));
    }
    for (t, shown) in [
        (1.0, "= 1 s"),
        (-5.0, "= -5 s"),
        (1e-4 + 1e-9, "= 0.0001000010"),
    ] {
        v.push(case(
            &format!("{do_step}(t = {t}, FMU time 1e-4)"),
            Running,
            move |s| s.do_step(t, 1e-4),
            &[
                do_step,
                "currentCommunicationPoint",
                shown,
                "does not match the FMU time 0.0001 s",
            ],
        ));
    }
    v.push(case(
        &format!("{do_step}(t = NaN)"),
        Running,
        |s| s.do_step(f64::NAN, 1e-4),
        &[do_step, "currentCommunicationPoint must be finite", "NaN"],
    ));
    let setup = name(Function::SetupExperiment);
    v.push(case(
        &format!("{setup}(startTime = NaN)"),
        Instantiated,
        |s| experiment(s, None, f64::NAN, None),
        &[setup, "startTime must be finite", "NaN"],
    ));
    v.push(case(
        &format!("{setup}(tolerance = -1)"),
        Instantiated,
        |s| experiment(s, Some(-1.0), 0.0, None),
        &[setup, "tolerance must be finite and > 0", "-1"],
    ));
    v.push(case(
        &format!("{setup}(stopTime < startTime)"),
        Instantiated,
        |s| experiment(s, None, 2.0, Some(1.0)),
        &[
            setup,
            "stopTime must be finite and >= startTime = 2",
            "got 1",
        ],
    ));

    // --- other arguments -----------------------------------------------------------------------
    v.push(case(
        &format!("{logging}(unknown category)"),
        Running,
        |s| s.set_debug_logging(true, &["logEverything"]),
        &[
            logging,
            "unknown log category \"logEverything\"",
            "logCalls",
        ],
    ));
    v.push(case(
        &format!("{deserialize}(16 garbage bytes)"),
        Running,
        |s| {
            let mut st = ptr::null_mut();
            // SAFETY: a live instance; `st` starts NULL.
            unsafe { s.deserialize_state(&[0x5a; 16], &mut st) }
        },
        &[deserialize, "16 bytes are too few"],
    ));
    let serialize = name(Function::SerializeFMUstate);
    v.push(case(
        &format!("{serialize}(buffer one byte short)"),
        Running,
        |s| {
            let mut st = ptr::null_mut();
            assert_eq!(s.get_state(&mut st), Status::OK);
            let mut n = 0usize;
            // SAFETY: `st` is a live state of this instance, freed before returning.
            unsafe {
                assert_eq!(s.state_size(st, &mut n), Status::OK);
                let mut buf = vec![0u8; n];
                let r = s.serialize_state(st, &mut buf, n - 1);
                assert_eq!(s.free_state(&mut st), Status::OK);
                r
            }
        },
        &[serialize, "bytes"],
    ));
    v.push(case(
        &format!("{set_state}(a well-formed state whose last value is NaN)"),
        Running,
        |s| {
            let mut buf = state_bytes(s);
            // the body ends with the simulation state, whose last value is a float (a tunable
            // transmission-error phase)
            let n = buf.len();
            buf.truncate(n - 8);
            let at = buf.len() - 8;
            buf[at..].copy_from_slice(&f64::NAN.to_le_bytes());
            fmi_driver::seal_state(&mut buf);
            let mut st = ptr::null_mut();
            // SAFETY: `st` is a live state of this instance once deserialised, freed after.
            unsafe {
                assert_eq!(s.deserialize_state(&buf, &mut st), Status::OK);
                let r = s.set_state(st);
                assert_eq!(s.free_state(&mut st), Status::OK);
                r
            }
        },
        &[set_state, "FMU state not restored", "NaN: must be finite"],
    ));
    if !fmi3 {
        let mut discard = case(
            "fmi2GetRealStatus(kind = 99)",
            Running,
            |s| {
                let Fns::Fmi2(f) = s.fns() else {
                    unreachable!()
                };
                let mut x = 0.0;
                // SAFETY: a live instance, a writable output.
                unsafe { (f.get_real_status)(s.raw(), 99, &mut x) }
            },
            &[],
        );
        discard.want = Status::Discard;
        v.push(discard);
    }
    if fmi3 {
        v.extend(fmi3_only());
    }

    v.extend(parameters::cases());
    v
}

/// The FMI 3.0 arguments FMI 2.0 does not have: `nValues`, the outputs of `fmi3DoStep`, value
/// references of the types and clocks the FMU does not have.
fn fmi3_only() -> Vec<Case> {
    use gearbox::fmu::exports::*;
    use At::*;
    let mut v = Vec::new();
    let speed = vr("input.speed");
    v.push(case(
        "fmi3GetFloat64(nValues = 2, nValueReferences = 1)",
        Running,
        move |s| {
            let mut x = [0.0; 2];
            // SAFETY: a live instance; the count is refused before the arrays are read.
            unsafe { fmi3GetFloat64(s.raw(), &speed, 1, x.as_mut_ptr(), 2) }
        },
        &[
            "fmi3GetFloat64",
            "nValues = 2 does not equal nValueReferences = 1",
            "scalar",
        ],
    ));
    v.push(case(
        "fmi3SetFloat64(nValues = 0, nValueReferences = 1)",
        Running,
        move |s| {
            // SAFETY: as above.
            unsafe { fmi3SetFloat64(s.raw(), &speed, 1, &1.0, 0) }
        },
        &[
            "fmi3SetFloat64",
            "nValues = 0 does not equal nValueReferences = 1",
        ],
    ));
    for (i, what) in [
        "eventHandlingNeeded",
        "terminateSimulation",
        "earlyReturn",
        "lastSuccessfulTime",
    ]
    .into_iter()
    .enumerate()
    {
        v.push(case(
            &format!("fmi3DoStep({what} = NULL)"),
            Running,
            move |s| {
                let (mut b, mut last) = ([9u8; 3], f64::NAN);
                let [b0, b1, b2] = &mut b;
                let mut p: [*mut u8; 3] = [b0, b1, b2];
                let mut t: *mut f64 = &mut last;
                if i < 3 {
                    p[i] = ptr::null_mut();
                } else {
                    t = ptr::null_mut();
                }
                // SAFETY: a live instance; the NULL output is refused before the step.
                let st = unsafe { fmi3DoStep(s.raw(), 1e-4, 1e-4, 1, p[0], p[1], p[2], t) };
                assert!(
                    last.is_nan() && b == [9; 3],
                    "a refused step wrote an output"
                );
                st
            },
            &["fmi3DoStep", &format!("{what} is NULL")],
        ));
    }
    v.push(case(
        "fmi3GetUInt16(vr = input.speed)",
        Running,
        move |s| {
            let mut x = 0u16;
            // SAFETY: a live instance, one value reference, one output.
            unsafe { fmi3GetUInt16(s.raw(), &speed, 1, &mut x, 1) }
        },
        &[
            "fmi3GetUInt16",
            &format!("value reference {speed} is not a UInt16 variable"),
            "no UInt16 variables",
        ],
    ));
    v.push(case(
        "fmi3SetBinary(vr = 5)",
        Instantiated,
        |s| {
            let bytes = [1u8, 2];
            let (sizes, vals) = ([2usize], [bytes.as_ptr()]);
            // SAFETY: a live instance, one value reference with one binary value.
            unsafe { fmi3SetBinary(s.raw(), &5, 1, sizes.as_ptr(), vals.as_ptr(), 1) }
        },
        &[
            "fmi3SetBinary",
            "value reference 5 is not a Binary variable",
        ],
    ));
    v.push(case(
        "fmi3SetClock(vr = 5)",
        Running,
        |s| {
            // SAFETY: a live instance, one value reference with one clock value.
            unsafe { fmi3SetClock(s.raw(), &5, 1, &1) }
        },
        &["fmi3SetClock", "no clocks", "Event Mode"],
    ));
    v
}
