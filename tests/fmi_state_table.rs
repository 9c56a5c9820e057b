//! The FMI 2.0 Co-Simulation state table (FMI 2.0.5 section 4.2.4, "Allowed Function Calls"),
//! cell by cell, through the gearbox FMU's exported C functions in process.
//!
//! For every state S of [`STATES`] and every function F of [`TABLE`]: a fresh instance is
//! driven to S, F is called once with valid arguments, and the status and log are checked
//! against the expected cell; afterwards the instance must still be usable (`fmi2Reset`
//! returns fmi2OK and puts it back into Instantiated, `fmi2FreeInstance` frees it), except
//! after F = `fmi2FreeInstance` itself.
//!
//! Cells: 31 functions x 5 states = 155. The functions are the 31 of the FMI 2.0 CS API that
//! take a component (the layer's "34 functions" also count `fmi2GetTypesPlatform`,
//! `fmi2GetVersion` and `fmi2Instantiate`, which take none and have no state to test).
//!
//! States left out (not reachable through the gearbox FMU, so not tested):
//! * stepInProgress / stepCanceled: `fmi2DoStep` is synchronous, never returns fmi2Pending.
//! * stepFailed: `fmi2DoStep` never returns fmi2Discard.
//! * Fatal: only reached by a panic inside `fmi2Reset` / `fmi2SetFMUstate` or a failed
//!   rollback, which valid calls cannot trigger.
//!
//! Error is reached as the layer defines it (a function failing for a model reason, not a
//! refused call): an invalid configuration (`drive = "fast"`) makes
//! `fmi2ExitInitializationMode` fail, and the instance enters Error.
//!
//! Valid arguments per function: Set* write an input where the type has one (Real:
//! `output.loadTorque`); the gearbox has no Integer/Boolean/String inputs, so those write a
//! fixed parameter (`bearing.balls`, `shaft.rigid`, `drive`) with its start value, which is
//! legal but refused as "fixed parameter" after initialisation. Get* read an output where the
//! type has one (`stage1.meshForce`, `mesh.contactLoss`), else a parameter
//! (`shaft.input.elements`, `drive`). `fmi2SetFMUstate` / serialisation use a state taken in S
//! (for Error: taken in Instantiated before the failure, since the layer refuses
//! `fmi2GetFMUstate` in Error - see [`KNOWN_DEVIATIONS`]). Status queries use the kinds the
//! spec defines for their type (`fmi2DoStepStatus`, `fmi2LastSuccessfulTime`,
//! `fmi2Terminated`, `fmi2PendingStatus`).
//!
//! Legal cells assert the exact status: fmi2OK, fmi2Discard (status information the slave
//! cannot provide; its log line is filtered while logging is off, so not asserted), or fmi2Error for a documented reason named in the log ("not supported"
//! for the capabilities that are false, "fixed parameter"); never an "illegal call sequence"
//! line. Illegal cells assert fmi2Error and a log line "<function>: illegal call sequence
//! (state: <S>)" - except `fmi2CancelStep`, which the layer words as "no step is in progress"
//! (still fmi2Error, still naming the function and the state).

use std::ffi::{c_void, CStr, CString};
use std::os::raw::c_char;
use std::ptr;
use std::sync::Mutex;

use gearbox::fmi::types::*;
use gearbox::fmu::exports::*;
use gearbox::fmu::table::by_name;
use gearbox::fmu::GUID;

// ----- the table --------------------------------------------------------------------------

/// The states tested, in the column order of [`TABLE`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum St {
    Instantiated,
    InitializationMode,
    /// slaveInitialized after one `fmi2DoStep`.
    StepComplete,
    Terminated,
    Error,
}

const STATES: [St; 5] = [
    St::Instantiated,
    St::InitializationMode,
    St::StepComplete,
    St::Terminated,
    St::Error,
];

impl St {
    /// The layer's name of the state, as written in its log lines.
    fn layer_name(self) -> &'static str {
        match self {
            St::Instantiated => "Instantiated",
            St::InitializationMode => "InitializationMode",
            St::StepComplete => "StepComplete",
            St::Terminated => "Terminated",
            St::Error => "Error",
        }
    }
}

/// The expected outcome of one cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum E {
    /// Legal, fmi2OK.
    Ok,
    /// Legal, fmi2Discard (status not available).
    Discard,
    /// Legal by the table, but fmi2Error for the reason in the log line.
    Refused(&'static str),
    /// Not allowed in this state: fmi2Error, "illegal call sequence".
    Illegal,
}

const OK: E = E::Ok;
const DISC: E = E::Discard;
const NO: E = E::Illegal;
const UNSUP: E = E::Refused("not supported");
const FIXED: E = E::Refused("fixed parameter");

/// The FMI 2.0 CS state table restricted to the states above, with the gearbox FMU's
/// documented outcome in each legal cell. Columns: Instantiated, InitializationMode,
/// StepComplete, Terminated, Error.
#[rustfmt::skip]
const TABLE: [(&str, [E; 5]); 31] = [
    //                                    Inst   Init   Done   Term   Error
    ("fmi2SetDebugLogging",              [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi2SetupExperiment",              [OK,    NO,    NO,    NO,    NO   ]),
    ("fmi2EnterInitializationMode",      [OK,    NO,    NO,    NO,    NO   ]),
    ("fmi2ExitInitializationMode",       [NO,    OK,    NO,    NO,    NO   ]),
    ("fmi2Terminate",                    [NO,    NO,    OK,    NO,    NO   ]),
    ("fmi2Reset",                        [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi2GetReal",                      [NO,    OK,    OK,    OK,    OK   ]),
    ("fmi2GetInteger",                   [NO,    OK,    OK,    OK,    OK   ]),
    ("fmi2GetBoolean",                   [NO,    OK,    OK,    OK,    OK   ]),
    ("fmi2GetString",                    [NO,    OK,    OK,    OK,    OK   ]),
    ("fmi2SetReal",                      [OK,    OK,    OK,    NO,    NO   ]),
    ("fmi2SetInteger",                   [OK,    OK,    FIXED, NO,    NO   ]),
    ("fmi2SetBoolean",                   [OK,    OK,    FIXED, NO,    NO   ]),
    ("fmi2SetString",                    [OK,    OK,    FIXED, NO,    NO   ]),
    ("fmi2GetFMUstate",                  [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi2SetFMUstate",                  [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi2FreeFMUstate",                 [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi2SerializedFMUstateSize",       [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi2SerializeFMUstate",            [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi2DeSerializeFMUstate",          [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi2GetDirectionalDerivative",     [NO,    UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi2SetRealInputDerivatives",      [UNSUP, UNSUP, UNSUP, NO,    NO   ]),
    ("fmi2GetRealOutputDerivatives",     [NO,    NO,    UNSUP, UNSUP, UNSUP]),
    ("fmi2DoStep",                       [NO,    NO,    OK,    NO,    NO   ]),
    ("fmi2CancelStep",                   [NO,    NO,    NO,    NO,    NO   ]),
    ("fmi2GetStatus",                    [NO,    NO,    DISC,  DISC,  NO   ]),
    ("fmi2GetRealStatus",                [NO,    NO,    OK,    OK,    NO   ]),
    ("fmi2GetIntegerStatus",             [NO,    NO,    DISC,  DISC,  NO   ]),
    ("fmi2GetBooleanStatus",             [NO,    NO,    OK,    OK,    NO   ]),
    ("fmi2GetStringStatus",              [NO,    NO,    DISC,  DISC,  NO   ]),
    ("fmi2FreeInstance",                 [OK,    OK,    OK,    OK,    OK   ]),
];

/// Cells where the layer disagrees with the spec's table: (function, state, what the layer
/// does, why). The layer is not changed by this test; the observed outcome is asserted
/// instead, so that a fix shows up as a failure here and the entry can be removed.
/// Cells where the layer knowingly departs from the spec table (none: fmi2GetFMUstate in
/// Error, refused at first, is allowed now as the FMI 2.0 CS table says).
const KNOWN_DEVIATIONS: [(&str, St, E, &str); 0] = [];

fn expected(func: &str, s: St) -> E {
    if let Some(d) = KNOWN_DEVIATIONS
        .iter()
        .find(|(f, st, _, _)| *f == func && *st == s)
    {
        return d.2;
    }
    let col = STATES.iter().position(|&x| x == s).unwrap();
    TABLE.iter().find(|(f, _)| *f == func).unwrap().1[col]
}

// ----- an instance with a recording logger --------------------------------------------------

#[derive(Default)]
struct Log(Mutex<Vec<String>>);

/// Logger without the C-variadic tail: ABI-compatible on x86_64 / AArch64 when the caller
/// passes no variadic arguments (the layer never does; see tests/fmi_layer.rs).
unsafe extern "C" fn record(
    env: *mut c_void,
    _name: fmi2String,
    _status: Status,
    _category: fmi2String,
    message: fmi2String,
) {
    let log = unsafe { &*env.cast::<Log>() };
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .replace("%%", "%");
    log.0.lock().unwrap().push(text);
}

type VariadicLogger =
    unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String, ...);
type FixedLogger = unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String);

fn vr(name: &str) -> u32 {
    by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .spec
        .vr
}

/// One instance driven to a state, with an FMU state taken in it and its serialised bytes.
struct Inst {
    c: fmi2Component,
    log: Box<Log>,
    state: fmi2FMUstate,
    bytes: Vec<u8>,
    /// The FMU time (where the next `fmi2DoStep` starts).
    time: f64,
}

impl Inst {
    fn new() -> Inst {
        let log = Box::new(Log::default());
        let fixed: FixedLogger = record;
        // SAFETY: see `record`.
        let logger = unsafe { std::mem::transmute::<FixedLogger, VariadicLogger>(fixed) };
        let cb = fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&*log as *const Log).cast_mut().cast(),
        };
        let guid = CString::new(GUID).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                c"gearbox".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                ptr::null(),
                &cb,
                fmi2False,
                fmi2False,
            )
        };
        // The layer silences panic output process-wide on instantiation; restore the harness'.
        drop(std::panic::take_hook());
        assert!(!c.is_null());
        Inst {
            c,
            log,
            state: ptr::null_mut(),
            bytes: Vec::new(),
            time: 0.0,
        }
    }

    fn lines(&self) -> Vec<String> {
        self.log.0.lock().unwrap().clone()
    }

    fn last(&self) -> String {
        self.lines().last().cloned().unwrap_or_default()
    }

    fn ok(&self, st: Status, what: &str) {
        assert_eq!(st, Status::OK, "{what}: {}", self.last());
    }

    /// Takes an FMU state into `self.state` and serialises it into `self.bytes`.
    fn take_state(&mut self) {
        let c = self.c;
        let st = unsafe { fmi2GetFMUstate(c, &mut self.state) };
        self.ok(st, "take state");
        let mut n = 0usize;
        self.ok(
            unsafe { fmi2SerializedFMUstateSize(c, self.state, &mut n) },
            "state size",
        );
        let mut buf = vec![0u8; n];
        self.ok(
            unsafe { fmi2SerializeFMUstate(c, self.state, buf.as_mut_ptr().cast(), n) },
            "serialize",
        );
        self.bytes = buf;
    }

    fn init(&self) {
        let c = self.c;
        self.ok(
            unsafe { fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) },
            "setup",
        );
        self.ok(unsafe { fmi2EnterInitializationMode(c) }, "enter init");
    }

    /// A fresh instance in state `s`.
    fn in_state(s: St) -> Inst {
        let mut f = Inst::new();
        let c = f.c;
        match s {
            St::Instantiated => {}
            St::InitializationMode => f.init(),
            St::StepComplete | St::Terminated => {
                f.init();
                f.ok(unsafe { fmi2ExitInitializationMode(c) }, "exit init");
                f.ok(unsafe { fmi2DoStep(c, 0.0, 1e-3, fmi2True) }, "step");
                f.time = 1e-3;
                if s == St::Terminated {
                    f.ok(unsafe { fmi2Terminate(c) }, "terminate");
                }
            }
            St::Error => {
                // The state for SetFMUstate & co. is taken before the failure.
                f.take_state();
                let r = vr("drive");
                let v = c"fast";
                let p: *const c_char = v.as_ptr();
                f.ok(unsafe { fmi2SetString(c, &r, 1, &p) }, "set drive");
                f.init();
                let st = unsafe { fmi2ExitInitializationMode(c) };
                assert_eq!(st, Status::Error, "{}", f.last());
                assert!(
                    f.last().contains("(instance is now in state Error)"),
                    "{}",
                    f.last()
                );
                return f;
            }
        }
        f.take_state();
        f
    }

    /// Calls `func` once with valid arguments; `fmi2OK` for `fmi2FreeInstance` (void).
    fn call(&mut self, func: &str) -> Status {
        let c = self.c;
        unsafe {
            match func {
                "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, fmi2True, 0, ptr::null()),
                "fmi2SetupExperiment" => {
                    fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0)
                }
                "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
                "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
                "fmi2Terminate" => fmi2Terminate(c),
                "fmi2Reset" => fmi2Reset(c),
                "fmi2GetReal" => {
                    let r = vr("stage1.meshForce");
                    let mut x = f64::NAN;
                    let st = fmi2GetReal(c, &r, 1, &mut x);
                    assert!(st != Status::OK || x.is_finite(), "value {x}");
                    st
                }
                "fmi2GetInteger" => {
                    let r = vr("shaft.input.elements");
                    let mut i = -1;
                    let st = fmi2GetInteger(c, &r, 1, &mut i);
                    assert!(st != Status::OK || i > 0, "value {i}");
                    st
                }
                "fmi2GetBoolean" => {
                    let r = vr("mesh.contactLoss");
                    let mut b = -1;
                    let st = fmi2GetBoolean(c, &r, 1, &mut b);
                    assert!(st != Status::OK || b == 0 || b == 1, "value {b}");
                    st
                }
                "fmi2GetString" => {
                    let r = vr("drive");
                    let mut p: fmi2String = ptr::null();
                    let st = fmi2GetString(c, &r, 1, &mut p);
                    if st == Status::OK {
                        let s = CStr::from_ptr(p).to_string_lossy();
                        assert!(s == "speed" || s == "fast", "value {s:?}");
                    }
                    st
                }
                "fmi2SetReal" => {
                    let r = vr("output.loadTorque");
                    fmi2SetReal(c, &r, 1, &100.0)
                }
                "fmi2SetInteger" => {
                    let r = vr("bearing.balls");
                    fmi2SetInteger(c, &r, 1, &8)
                }
                "fmi2SetBoolean" => {
                    let r = vr("shaft.rigid");
                    fmi2SetBoolean(c, &r, 1, &fmi2False)
                }
                "fmi2SetString" => {
                    let r = vr("drive");
                    let p: *const c_char = c"speed".as_ptr();
                    fmi2SetString(c, &r, 1, &p)
                }
                "fmi2GetFMUstate" => {
                    let mut s: fmi2FMUstate = ptr::null_mut();
                    let st = fmi2GetFMUstate(c, &mut s);
                    assert_eq!(st == Status::OK, !s.is_null());
                    if !s.is_null() {
                        assert_eq!(fmi2FreeFMUstate(c, &mut s), Status::OK);
                    }
                    st
                }
                "fmi2SetFMUstate" => fmi2SetFMUstate(c, self.state),
                "fmi2FreeFMUstate" => {
                    let st = fmi2FreeFMUstate(c, &mut self.state);
                    assert!(st != Status::OK || self.state.is_null());
                    st
                }
                "fmi2SerializedFMUstateSize" => {
                    let mut n = 0usize;
                    let st = fmi2SerializedFMUstateSize(c, self.state, &mut n);
                    assert!(st != Status::OK || n == self.bytes.len());
                    st
                }
                "fmi2SerializeFMUstate" => {
                    let mut buf = vec![0u8; self.bytes.len()];
                    let st =
                        fmi2SerializeFMUstate(c, self.state, buf.as_mut_ptr().cast(), buf.len());
                    assert!(st != Status::OK || buf == self.bytes);
                    st
                }
                "fmi2DeSerializeFMUstate" => {
                    let mut s: fmi2FMUstate = ptr::null_mut();
                    let st = fmi2DeSerializeFMUstate(
                        c,
                        self.bytes.as_ptr().cast(),
                        self.bytes.len(),
                        &mut s,
                    );
                    assert_eq!(st == Status::OK, !s.is_null());
                    if !s.is_null() {
                        assert_eq!(fmi2FreeFMUstate(c, &mut s), Status::OK);
                    }
                    st
                }
                "fmi2GetDirectionalDerivative" => {
                    let unknown = vr("stage1.meshForce");
                    let known = vr("output.loadTorque");
                    let mut dv = 0.0;
                    fmi2GetDirectionalDerivative(c, &unknown, 1, &known, 1, &1.0, &mut dv)
                }
                "fmi2SetRealInputDerivatives" => {
                    let r = vr("output.loadTorque");
                    fmi2SetRealInputDerivatives(c, &r, 1, &1, &0.0)
                }
                "fmi2GetRealOutputDerivatives" => {
                    let r = vr("stage1.meshForce");
                    let mut d = 0.0;
                    fmi2GetRealOutputDerivatives(c, &r, 1, &1, &mut d)
                }
                "fmi2DoStep" => fmi2DoStep(c, self.time, 1e-3, fmi2True),
                "fmi2CancelStep" => fmi2CancelStep(c),
                "fmi2GetStatus" => {
                    let mut v = Status::Pending;
                    fmi2GetStatus(c, fmi2DoStepStatus, &mut v)
                }
                "fmi2GetRealStatus" => {
                    let mut t = f64::NAN;
                    let st = fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t);
                    assert!(
                        st != Status::OK || t == self.time,
                        "last successful time {t}"
                    );
                    st
                }
                "fmi2GetIntegerStatus" => {
                    let mut i = 0;
                    fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i)
                }
                "fmi2GetBooleanStatus" => {
                    let mut b = -1;
                    let st = fmi2GetBooleanStatus(c, fmi2Terminated, &mut b);
                    assert!(st != Status::OK || b == fmi2False, "terminated {b}");
                    st
                }
                "fmi2GetStringStatus" => {
                    let mut p: fmi2String = ptr::null();
                    fmi2GetStringStatus(c, fmi2PendingStatus, &mut p)
                }
                "fmi2FreeInstance" => {
                    // FMU states need a live instance to be freed.
                    assert_eq!(fmi2FreeFMUstate(c, &mut self.state), Status::OK);
                    fmi2FreeInstance(c);
                    self.c = ptr::null_mut();
                    Status::OK
                }
                other => panic!("no call for {other}"),
            }
        }
    }

    /// Still usable: frees the FMU state, resets (fmi2OK, back in Instantiated), frees.
    fn check_usable_and_free(mut self) -> Result<(), String> {
        if self.c.is_null() {
            return Ok(()); // F was fmi2FreeInstance
        }
        let c = self.c;
        let mut problems = Vec::new();
        let st = unsafe { fmi2FreeFMUstate(c, &mut self.state) };
        if st != Status::OK {
            problems.push(format!("fmi2FreeFMUstate -> {}", st.name()));
        }
        let st = unsafe { fmi2Reset(c) };
        if st != Status::OK {
            problems.push(format!("fmi2Reset -> {} ({})", st.name(), self.last()));
        }
        let st = unsafe { fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) };
        if st != Status::OK {
            problems.push(format!(
                "not Instantiated after fmi2Reset: fmi2SetupExperiment -> {} ({})",
                st.name(),
                self.last()
            ));
        }
        unsafe { fmi2FreeInstance(c) };
        self.c = ptr::null_mut();
        if problems.is_empty() {
            Ok(())
        } else {
            Err(problems.join("; "))
        }
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        if !self.c.is_null() {
            unsafe {
                fmi2FreeFMUstate(self.c, &mut self.state);
                fmi2FreeInstance(self.c);
            }
        }
    }
}

/// What an illegal call's log line says (the function, the reason, the state).
fn illegal_line(func: &str, s: St) -> String {
    let why = if func == "fmi2CancelStep" {
        // The layer's wording for the one function that is illegal in every reachable state.
        "no step is in progress (fmi2DoStep never returns fmi2Pending)"
    } else {
        "illegal call sequence"
    };
    format!("{func}: {why} (state: {})", s.layer_name())
}

/// Runs one cell; `Err` describes the mismatch.
fn run_cell(func: &str, s: St) -> Result<(), String> {
    let want = expected(func, s);
    let mut f = Inst::in_state(s);
    let before = f.lines().len();
    let got = f.call(func);
    let new: Vec<String> = f.lines()[before..].to_vec();
    let has = |needle: &str| new.iter().any(|l| l.contains(needle));
    let ctx = || format!("got {}, log {new:?}", got.name());
    let verdict = match want {
        E::Ok | E::Discard | E::Refused(_) if has("illegal call sequence") => {
            Err(format!("legal, but refused as illegal: {}", ctx()))
        }
        E::Ok if got != Status::OK => Err(format!("expected fmi2OK: {}", ctx())),
        // fmi2Discard lines are filtered by the log categories (logging is off here).
        E::Discard if got != Status::Discard => Err(format!("expected fmi2Discard: {}", ctx())),
        E::Refused(why) if got != Status::Error || !has(func) || !has(why) => Err(format!(
            "expected fmi2Error naming {func} and {why:?}: {}",
            ctx()
        )),
        E::Illegal if got != Status::Error || !has(&illegal_line(func, s)) => Err(format!(
            "expected fmi2Error with {:?}: {}",
            illegal_line(func, s),
            ctx()
        )),
        _ => Ok(()),
    };
    let usable = f
        .check_usable_and_free()
        .map_err(|e| format!("not usable afterwards: {e}"));
    verdict.and(usable)
}

#[test]
fn every_function_in_every_state_follows_the_fmi2_cs_state_table() {
    // The table lists each function once, and the deviations refer to cells of it.
    for (i, (f, _)) in TABLE.iter().enumerate() {
        assert!(!TABLE[..i].iter().any(|(g, _)| g == f), "{f} twice");
    }
    for (f, s, got, _) in KNOWN_DEVIATIONS {
        assert!(TABLE.iter().any(|(g, _)| *g == f), "{f}");
        let col = STATES.iter().position(|&x| x == s).unwrap();
        let spec = TABLE.iter().find(|(g, _)| *g == f).unwrap().1[col];
        assert_ne!(spec, got, "{f} in {s:?} is no deviation");
    }

    // Two workers (the machine has two cores; instances are independent).
    let cells: Vec<(&str, St)> = TABLE
        .iter()
        .flat_map(|(f, _)| STATES.iter().map(move |&s| (*f, s)))
        .collect();
    let (a, b) = cells.split_at(cells.len() / 2);
    let run = |part: Vec<(&'static str, St)>| {
        move || {
            part.into_iter()
                .filter_map(|(f, s)| run_cell(f, s).err().map(|e| format!("{f} in {s:?}: {e}")))
                .collect::<Vec<String>>()
        }
    };
    let ha = std::thread::spawn(run(a.to_vec()));
    let hb = std::thread::spawn(run(b.to_vec()));
    let mut failures = ha.join().unwrap();
    failures.extend(hb.join().unwrap());
    assert_eq!(cells.len(), 155);
    assert!(
        failures.is_empty(),
        "{} of {} cells disagree:\n{}",
        failures.len(),
        cells.len(),
        failures.join("\n")
    );
}

/// The three functions that take no component (the 32nd-34th of the FMI 2.0 CS API):
/// `fmi2GetTypesPlatform`, `fmi2GetVersion` and `fmi2Instantiate` are legal whatever state the
/// other instances are in, and leave those instances in their state: in each of the 5 states
/// (15 cells, 170 with the table above) they return "default", "2.0", a new independent
/// instance (and NULL with a logged reason for a wrong GUID), and afterwards the instance in
/// state S still answers `fmi2GetRealStatus` as the table says for S and is usable.
#[test]
fn functions_without_a_component_work_in_every_state_and_change_none() {
    let mut cells = 0;
    for s in STATES {
        let mut f = Inst::in_state(s);
        let platform = unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) };
        assert_eq!(platform.to_str().unwrap(), "default", "{s:?}");
        cells += 1;
        let version = unsafe { CStr::from_ptr(fmi2GetVersion()) };
        assert_eq!(version.to_str().unwrap(), "2.0", "{s:?}");
        cells += 1;
        let other = Inst::new();
        assert_eq!(
            unsafe { fmi2SetupExperiment(other.c, fmi2False, 0.0, 0.0, fmi2False, 0.0) },
            Status::OK
        );
        let log = Box::new(Log::default());
        let fixed: FixedLogger = record;
        let logger = unsafe { std::mem::transmute::<FixedLogger, VariadicLogger>(fixed) };
        let cb = fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&*log as *const Log).cast_mut().cast(),
        };
        let refused = unsafe {
            fmi2Instantiate(
                c"x".as_ptr(),
                fmi2CoSimulation,
                c"{wrong}".as_ptr(),
                ptr::null(),
                &cb,
                fmi2False,
                fmi2False,
            )
        };
        drop(std::panic::take_hook());
        assert!(refused.is_null(), "{s:?}");
        assert!(
            log.0
                .lock()
                .unwrap()
                .iter()
                .any(|l| l.contains("does not match")),
            "{s:?}"
        );
        cells += 1;
        // the instance in state s is untouched
        let want = expected("fmi2GetRealStatus", s);
        let got = f.call("fmi2GetRealStatus");
        match want {
            E::Ok => assert_eq!(got, Status::OK, "{s:?}: {}", f.last()),
            _ => assert!(
                got == Status::Error && f.last().contains(&illegal_line("fmi2GetRealStatus", s)),
                "{s:?}: {}",
                f.last()
            ),
        }
        f.check_usable_and_free().unwrap();
        other.check_usable_and_free().unwrap();
    }
    assert_eq!(cells + 155, 170);
}
