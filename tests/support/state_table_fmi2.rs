//! The FMI 2.0 half of `tests/fmi_state_table.rs`: the FMI 2.0 CS state table restricted to
//! the tested states, with the gearbox FMU's documented outcome in each legal cell, and one
//! call with valid arguments per function (the exported C function itself, in process).

use std::ffi::CStr;
use std::os::raw::c_char;
use std::ptr;

use gearbox::fmi::types::*;
use gearbox::fmu::exports::*;

use super::vr;

use super::{Inst, Row, E};

const OK: E = E::Ok;
const DISC: E = E::Discard;
const NO: E = E::Illegal;
const UNSUP: E = E::Refused("not supported");
const FIXED: E = E::Refused("fixed parameter");

/// The FMI 2.0 CS state table restricted to the states above, with the gearbox FMU's
/// documented outcome in each legal cell. Columns: Instantiated, InitializationMode,
/// StepComplete, Terminated, Error.
#[rustfmt::skip]
pub const TABLE: [Row; 31] = [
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

/// Calls `func` once with valid arguments (the exported function itself).
pub fn call(f: &mut Inst, func: &str) -> Status {
    let c = f.c();
    unsafe {
        match func {
            "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, fmi2True, 0, ptr::null()),
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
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
                let start = super::in_process::start_integer("shaft.input.elements");
                assert!(st != Status::OK || i == start, "value {i}");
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
                let r = vr("boundary.torsion");
                let mut p: fmi2String = ptr::null();
                let st = fmi2GetString(c, &r, 1, &mut p);
                if st == Status::OK {
                    let s = CStr::from_ptr(p).to_string_lossy();
                    assert!(s == "auto" || s == "fast", "value {s:?}");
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
                let r = vr("boundary.torsion");
                let p: *const c_char = c"auto".as_ptr();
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
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, f.state),
            "fmi2FreeFMUstate" => {
                let st = fmi2FreeFMUstate(c, &mut f.state);
                assert!(st != Status::OK || f.state.is_null());
                st
            }
            "fmi2SerializedFMUstateSize" => {
                let mut n = 0usize;
                let st = fmi2SerializedFMUstateSize(c, f.state, &mut n);
                assert!(st != Status::OK || n == f.bytes.len());
                st
            }
            "fmi2SerializeFMUstate" => {
                let mut buf = vec![0u8; f.bytes.len()];
                let st = fmi2SerializeFMUstate(c, f.state, buf.as_mut_ptr().cast(), buf.len());
                assert!(st != Status::OK || buf == f.bytes);
                st
            }
            "fmi2DeSerializeFMUstate" => {
                let mut s: fmi2FMUstate = ptr::null_mut();
                let st = fmi2DeSerializeFMUstate(c, f.bytes.as_ptr().cast(), f.bytes.len(), &mut s);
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
            "fmi2DoStep" => fmi2DoStep(c, f.time, 1e-3, fmi2True),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => {
                let mut v = Status::Pending;
                fmi2GetStatus(c, fmi2DoStepStatus, &mut v)
            }
            "fmi2GetRealStatus" => {
                let mut t = f64::NAN;
                let st = fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t);
                assert!(st != Status::OK || t == f.time, "last successful time {t}");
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
            "fmi2FreeInstance" => f.free_all(),
            other => panic!("no call for {other}"),
        }
    }
}

/// `fmi2GetTypesPlatform` and `fmi2GetVersion` answer their constants; the number of calls.
pub fn no_instance_calls() -> usize {
    // SAFETY: functions without arguments returning static C strings.
    let (platform, version) = unsafe {
        (
            CStr::from_ptr(fmi2GetTypesPlatform()),
            CStr::from_ptr(fmi2GetVersion()),
        )
    };
    assert_eq!(platform.to_str(), Ok("default"));
    assert_eq!(version.to_str(), Ok("2.0"));
    2
}
