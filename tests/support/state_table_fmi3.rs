//! The FMI 3.0 half of `tests/fmi_state_table.rs`: the FMI 3.0 Co-Simulation state table
//! (FMI 3.0.2 sections 2.3 and 4.2) for an FMU without Event Mode, clocks, structural
//! parameters and the other interfaces, restricted to the tested states, with the gearbox
//! FMU's documented outcome in each legal cell, and one call with valid arguments per function
//! (the exported C function itself, in process). Every one of the 75 exported functions is
//! here, in [`TABLE`] or in [`NO_INSTANCE`].
//!
//! The FMI 3.0 rules that differ from FMI 2.0: variables may be read in Instantiated (the
//! start values); a function of an interface or capability the FMU does not have (Event Mode,
//! Configuration Mode, clocks, derivatives, dependencies, model exchange, scheduled execution)
//! is never allowed, so it answers Error with the rule in every state; getters and setters of
//! the types the FMU does not use are legal where getters / setters are, and refuse any value
//! reference.

use std::ffi::{c_void, CStr, CString};
use std::os::raw::c_char;
use std::ptr;

use gearbox::fmi::types::Status;
use gearbox::fmi::types3::{fmi3FMUState, fmi3LogMessage};
use gearbox::fmu::exports::*;
use gearbox::fmu::GUID;

use super::{vr, Inst, Row, E};

const OK: E = E::Ok;
const NO: E = E::Illegal;
/// A capability or interface this FMU does not have.
const UNSUP: E = E::Refused("not supported");
const FIXED: E = E::Refused("fixed parameter");
/// A type this FMU has no variables of (the log line names the type).
const NOTY: E = E::Refused("variable: this FMU has no");

/// The functions that take no instance (the second test checks them in every state).
pub const NO_INSTANCE: [&str; 4] = [
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateScheduledExecution",
];

/// Columns: Instantiated, InitializationMode, StepMode, Terminated, after an error.
#[rustfmt::skip]
pub const TABLE: [Row; 71] = [
    //                                        Inst   Init   Step   Term   Error
    ("fmi3SetDebugLogging",                  [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3FreeInstance",                     [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3EnterInitializationMode",          [OK,    NO,    NO,    NO,    NO   ]),
    ("fmi3ExitInitializationMode",           [NO,    OK,    NO,    NO,    NO   ]),
    ("fmi3Terminate",                        [NO,    NO,    OK,    NO,    NO   ]),
    ("fmi3Reset",                            [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3GetFloat64",                       [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3SetFloat64",                       [OK,    OK,    OK,    NO,    NO   ]),
    ("fmi3GetInt32",                         [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3SetInt32",                         [OK,    OK,    FIXED, NO,    NO   ]),
    ("fmi3GetBoolean",                       [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3SetBoolean",                       [OK,    OK,    FIXED, NO,    NO   ]),
    ("fmi3GetString",                        [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3SetString",                        [OK,    OK,    FIXED, NO,    NO   ]),
    ("fmi3GetFloat32",                       [NOTY,  NOTY,  NOTY,  NOTY,  NOTY ]),
    ("fmi3SetFloat32",                       [NOTY,  NOTY,  NOTY,  NO,    NO   ]),
    ("fmi3GetInt8",                          [NOTY,  NOTY,  NOTY,  NOTY,  NOTY ]),
    ("fmi3SetInt8",                          [NOTY,  NOTY,  NOTY,  NO,    NO   ]),
    ("fmi3GetUInt8",                         [NOTY,  NOTY,  NOTY,  NOTY,  NOTY ]),
    ("fmi3SetUInt8",                         [NOTY,  NOTY,  NOTY,  NO,    NO   ]),
    ("fmi3GetInt16",                         [NOTY,  NOTY,  NOTY,  NOTY,  NOTY ]),
    ("fmi3SetInt16",                         [NOTY,  NOTY,  NOTY,  NO,    NO   ]),
    ("fmi3GetUInt16",                        [NOTY,  NOTY,  NOTY,  NOTY,  NOTY ]),
    ("fmi3SetUInt16",                        [NOTY,  NOTY,  NOTY,  NO,    NO   ]),
    ("fmi3GetUInt32",                        [NOTY,  NOTY,  NOTY,  NOTY,  NOTY ]),
    ("fmi3SetUInt32",                        [NOTY,  NOTY,  NOTY,  NO,    NO   ]),
    ("fmi3GetInt64",                         [NOTY,  NOTY,  NOTY,  NOTY,  NOTY ]),
    ("fmi3SetInt64",                         [NOTY,  NOTY,  NOTY,  NO,    NO   ]),
    ("fmi3GetUInt64",                        [NOTY,  NOTY,  NOTY,  NOTY,  NOTY ]),
    ("fmi3SetUInt64",                        [NOTY,  NOTY,  NOTY,  NO,    NO   ]),
    ("fmi3GetBinary",                        [NOTY,  NOTY,  NOTY,  NOTY,  NOTY ]),
    ("fmi3SetBinary",                        [NOTY,  NOTY,  NOTY,  NO,    NO   ]),
    // clocks are read and set only in Event Mode
    ("fmi3GetClock",                         [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3SetClock",                         [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetNumberOfContinuousStates",      [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3GetNumberOfEventIndicators",       [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3GetFMUState",                      [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3SetFMUState",                      [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3FreeFMUState",                     [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3SerializedFMUStateSize",           [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3SerializeFMUState",                [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3DeserializeFMUState",              [OK,    OK,    OK,    OK,    OK   ]),
    ("fmi3DoStep",                           [NO,    NO,    OK,    NO,    NO   ]),
    ("fmi3EnterEventMode",                   [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3EnterStepMode",                    [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3EvaluateDiscreteStates",           [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3UpdateDiscreteStates",             [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3EnterConfigurationMode",           [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3ExitConfigurationMode",            [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetNumberOfVariableDependencies",  [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetVariableDependencies",          [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetDirectionalDerivative",         [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetAdjointDerivative",             [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetOutputDerivatives",             [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetIntervalDecimal",               [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetIntervalFraction",              [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetShiftDecimal",                  [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetShiftFraction",                 [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3SetIntervalDecimal",               [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3SetIntervalFraction",              [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3SetShiftDecimal",                  [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3SetShiftFraction",                 [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3EnterContinuousTimeMode",          [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3CompletedIntegratorStep",          [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3SetTime",                          [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3SetContinuousStates",              [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetContinuousStateDerivatives",    [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetEventIndicators",               [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetContinuousStates",              [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3GetNominalsOfContinuousStates",    [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
    ("fmi3ActivateModelPartition",           [UNSUP, UNSUP, UNSUP, UNSUP, UNSUP]),
];

/// Calls `func` once with valid arguments (the exported function itself).
pub fn call(f: &mut Inst, func: &str) -> Status {
    let c = f.c();
    // one value reference of a type the FMU does not use, and scratch space for outputs
    let five = 5u32;
    let mut scratch = [0u64; 8];
    let out: *mut c_void = scratch.as_mut_ptr().cast();
    let (mut b, mut n, mut x) = ([9u8; 5], 7usize, [f64::NAN; 2]);
    // SAFETY (every call): the exported FMI 3.0 function with valid arguments for its C
    // signature: live instance, arrays of the given lengths, writable outputs.
    unsafe {
        match func {
            "fmi3SetDebugLogging" => fmi3SetDebugLogging(c, 1, 0, ptr::null()),
            "fmi3FreeInstance" => f.free_all(),
            "fmi3EnterInitializationMode" => fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi3ExitInitializationMode" => fmi3ExitInitializationMode(c),
            "fmi3Terminate" => fmi3Terminate(c),
            "fmi3Reset" => fmi3Reset(c),
            "fmi3GetFloat64" => {
                let r = vr("stage1.meshForce");
                let mut v = f64::NAN;
                let st = fmi3GetFloat64(c, &r, 1, &mut v, 1);
                assert!(st != Status::OK || v.is_finite(), "value {v}");
                st
            }
            "fmi3SetFloat64" => fmi3SetFloat64(c, &vr("output.loadTorque"), 1, &100.0, 1),
            "fmi3GetInt32" => {
                let mut i = -1;
                let st = fmi3GetInt32(c, &vr("shaft.input.elements"), 1, &mut i, 1);
                let start = super::in_process::start_integer("shaft.input.elements");
                assert!(st != Status::OK || i == start, "value {i}");
                st
            }
            "fmi3SetInt32" => fmi3SetInt32(c, &vr("bearing.balls"), 1, &8, 1),
            "fmi3GetBoolean" => {
                let mut v = 9u8;
                let st = fmi3GetBoolean(c, &vr("mesh.contactLoss"), 1, &mut v, 1);
                assert!(st != Status::OK || v <= 1, "value {v}");
                st
            }
            "fmi3SetBoolean" => fmi3SetBoolean(c, &vr("shaft.rigid"), 1, &0, 1),
            "fmi3GetString" => {
                let mut p: *const c_char = ptr::null();
                let st = fmi3GetString(c, &vr("boundary.torsion"), 1, &mut p, 1);
                if st == Status::OK {
                    let s = CStr::from_ptr(p).to_string_lossy();
                    assert!(s == "auto" || s == "fast", "value {s:?}");
                }
                st
            }
            "fmi3SetString" => fmi3SetString(c, &vr("boundary.torsion"), 1, &c"auto".as_ptr(), 1),
            "fmi3GetFloat32" => fmi3GetFloat32(c, &five, 1, out.cast(), 1),
            "fmi3SetFloat32" => fmi3SetFloat32(c, &five, 1, out.cast_const().cast(), 1),
            "fmi3GetInt8" => fmi3GetInt8(c, &five, 1, out.cast(), 1),
            "fmi3SetInt8" => fmi3SetInt8(c, &five, 1, out.cast_const().cast(), 1),
            "fmi3GetUInt8" => fmi3GetUInt8(c, &five, 1, out.cast(), 1),
            "fmi3SetUInt8" => fmi3SetUInt8(c, &five, 1, out.cast_const().cast(), 1),
            "fmi3GetInt16" => fmi3GetInt16(c, &five, 1, out.cast(), 1),
            "fmi3SetInt16" => fmi3SetInt16(c, &five, 1, out.cast_const().cast(), 1),
            "fmi3GetUInt16" => fmi3GetUInt16(c, &five, 1, out.cast(), 1),
            "fmi3SetUInt16" => fmi3SetUInt16(c, &five, 1, out.cast_const().cast(), 1),
            "fmi3GetUInt32" => fmi3GetUInt32(c, &five, 1, out.cast(), 1),
            "fmi3SetUInt32" => fmi3SetUInt32(c, &five, 1, out.cast_const().cast(), 1),
            "fmi3GetInt64" => fmi3GetInt64(c, &five, 1, out.cast(), 1),
            "fmi3SetInt64" => fmi3SetInt64(c, &five, 1, out.cast_const().cast(), 1),
            "fmi3GetUInt64" => fmi3GetUInt64(c, &five, 1, out.cast(), 1),
            "fmi3SetUInt64" => fmi3SetUInt64(c, &five, 1, out.cast_const().cast(), 1),
            "fmi3GetBinary" => {
                let mut sizes = [0usize; 1];
                let mut vals = [ptr::null::<u8>(); 1];
                fmi3GetBinary(c, &five, 1, sizes.as_mut_ptr(), vals.as_mut_ptr(), 1)
            }
            "fmi3SetBinary" => {
                let bytes = [1u8, 2, 3];
                let (sizes, vals) = ([3usize], [bytes.as_ptr()]);
                fmi3SetBinary(c, &five, 1, sizes.as_ptr(), vals.as_ptr(), 1)
            }
            "fmi3GetClock" => fmi3GetClock(c, &five, 1, b.as_mut_ptr()),
            "fmi3SetClock" => fmi3SetClock(c, &five, 1, b.as_ptr()),
            "fmi3GetNumberOfContinuousStates" => {
                let st = fmi3GetNumberOfContinuousStates(c, &mut n);
                assert!(st != Status::OK || n == 0, "{n} continuous states");
                st
            }
            "fmi3GetNumberOfEventIndicators" => {
                let st = fmi3GetNumberOfEventIndicators(c, &mut n);
                assert!(st != Status::OK || n == 0, "{n} event indicators");
                st
            }
            "fmi3GetFMUState" => {
                let mut s: fmi3FMUState = ptr::null_mut();
                let st = fmi3GetFMUState(c, &mut s);
                assert_eq!(st == Status::OK, !s.is_null());
                if !s.is_null() {
                    assert_eq!(fmi3FreeFMUState(c, &mut s), Status::OK);
                }
                st
            }
            "fmi3SetFMUState" => fmi3SetFMUState(c, f.state),
            "fmi3FreeFMUState" => {
                let st = fmi3FreeFMUState(c, &mut f.state);
                assert!(st != Status::OK || f.state.is_null());
                st
            }
            "fmi3SerializedFMUStateSize" => {
                let mut size = 0usize;
                let st = fmi3SerializedFMUStateSize(c, f.state, &mut size);
                assert!(st != Status::OK || size == f.bytes.len());
                st
            }
            "fmi3SerializeFMUState" => {
                let mut buf = vec![0u8; f.bytes.len()];
                let st = fmi3SerializeFMUState(c, f.state, buf.as_mut_ptr(), buf.len());
                assert!(st != Status::OK || buf == f.bytes);
                st
            }
            "fmi3DeserializeFMUState" => {
                let mut s: fmi3FMUState = ptr::null_mut();
                let st = fmi3DeserializeFMUState(c, f.bytes.as_ptr(), f.bytes.len(), &mut s);
                assert_eq!(st == Status::OK, !s.is_null());
                if !s.is_null() {
                    assert_eq!(fmi3FreeFMUState(c, &mut s), Status::OK);
                }
                st
            }
            "fmi3DoStep" => {
                let (mut ev, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
                let st = fmi3DoStep(
                    c, f.time, 1e-3, 1, &mut ev, &mut term, &mut early, &mut last,
                );
                if st == Status::OK {
                    assert_eq!((ev, term, early), (0, 0, 0), "fmi3DoStep flags");
                    assert_eq!(last, f.time + 1e-3, "lastSuccessfulTime");
                    f.time = last;
                }
                st
            }
            "fmi3EnterEventMode" => fmi3EnterEventMode(c),
            "fmi3EnterStepMode" => fmi3EnterStepMode(c),
            "fmi3EvaluateDiscreteStates" => fmi3EvaluateDiscreteStates(c),
            "fmi3UpdateDiscreteStates" => {
                let [b0, b1, b2, b3, b4] = &mut b;
                fmi3UpdateDiscreteStates(c, b0, b1, b2, b3, b4, &mut x[0])
            }
            "fmi3EnterConfigurationMode" => fmi3EnterConfigurationMode(c),
            "fmi3ExitConfigurationMode" => fmi3ExitConfigurationMode(c),
            "fmi3GetNumberOfVariableDependencies" => {
                fmi3GetNumberOfVariableDependencies(c, vr("stage1.meshForce"), &mut n)
            }
            "fmi3GetVariableDependencies" => {
                let (mut e, mut i, mut k, mut kind) = (0usize, 0u32, 0usize, 0);
                fmi3GetVariableDependencies(
                    c,
                    vr("stage1.meshForce"),
                    &mut e,
                    &mut i,
                    &mut k,
                    &mut kind,
                    1,
                )
            }
            "fmi3GetDirectionalDerivative" => {
                let (u, k, seed) = (vr("stage1.meshForce"), vr("output.loadTorque"), 1.0);
                fmi3GetDirectionalDerivative(c, &u, 1, &k, 1, &seed, 1, x.as_mut_ptr(), 1)
            }
            "fmi3GetAdjointDerivative" => {
                let (u, k, seed) = (vr("stage1.meshForce"), vr("output.loadTorque"), 1.0);
                fmi3GetAdjointDerivative(c, &u, 1, &k, 1, &seed, 1, x.as_mut_ptr(), 1)
            }
            "fmi3GetOutputDerivatives" => {
                fmi3GetOutputDerivatives(c, &vr("stage1.meshForce"), 1, &1, x.as_mut_ptr(), 1)
            }
            "fmi3GetIntervalDecimal" => {
                let mut q = 0;
                fmi3GetIntervalDecimal(c, &five, 1, x.as_mut_ptr(), &mut q)
            }
            "fmi3GetIntervalFraction" => {
                let (mut a, mut r, mut q) = (0u64, 0u64, 0);
                fmi3GetIntervalFraction(c, &five, 1, &mut a, &mut r, &mut q)
            }
            "fmi3GetShiftDecimal" => fmi3GetShiftDecimal(c, &five, 1, x.as_mut_ptr()),
            "fmi3GetShiftFraction" => {
                let (mut a, mut r) = (0u64, 0u64);
                fmi3GetShiftFraction(c, &five, 1, &mut a, &mut r)
            }
            "fmi3SetIntervalDecimal" => fmi3SetIntervalDecimal(c, &five, 1, &1e-3),
            "fmi3SetIntervalFraction" => fmi3SetIntervalFraction(c, &five, 1, &1, &1000),
            "fmi3SetShiftDecimal" => fmi3SetShiftDecimal(c, &five, 1, &0.0),
            "fmi3SetShiftFraction" => fmi3SetShiftFraction(c, &five, 1, &0, &1000),
            "fmi3EnterContinuousTimeMode" => fmi3EnterContinuousTimeMode(c),
            "fmi3CompletedIntegratorStep" => {
                let (mut enter, mut stop) = (9u8, 9u8);
                fmi3CompletedIntegratorStep(c, 1, &mut enter, &mut stop)
            }
            "fmi3SetTime" => fmi3SetTime(c, f.time),
            "fmi3SetContinuousStates" => fmi3SetContinuousStates(c, ptr::null(), 0),
            "fmi3GetContinuousStateDerivatives" => {
                fmi3GetContinuousStateDerivatives(c, ptr::null_mut(), 0)
            }
            "fmi3GetEventIndicators" => fmi3GetEventIndicators(c, ptr::null_mut(), 0),
            "fmi3GetContinuousStates" => fmi3GetContinuousStates(c, ptr::null_mut(), 0),
            "fmi3GetNominalsOfContinuousStates" => {
                fmi3GetNominalsOfContinuousStates(c, ptr::null_mut(), 0)
            }
            "fmi3ActivateModelPartition" => fmi3ActivateModelPartition(c, five, f.time),
            other => panic!("no call for {other}"),
        }
    }
}

/// The lines a logger without an instance receives (for the refusing instantiations).
unsafe extern "C" fn record(
    env: *mut c_void,
    _status: Status,
    _cat: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: `env` is the caller's `Vec<String>`; `msg` is NUL-terminated.
    unsafe {
        let lines = &mut *env.cast::<Vec<String>>();
        lines.push(CStr::from_ptr(msg).to_string_lossy().into_owned());
    }
}

/// `fmi3GetVersion` answers "3.0"; model exchange and scheduled execution are refused (NULL)
/// with a logged reason; the number of calls.
pub fn no_instance_calls() -> usize {
    let token = CString::new(GUID).unwrap();
    let mut lines: Vec<String> = Vec::new();
    let env: *mut c_void = (&mut lines as *mut Vec<String>).cast();
    // SAFETY: valid C strings, a logger that writes to `lines`, which outlives the calls.
    unsafe {
        assert_eq!(CStr::from_ptr(fmi3GetVersion()).to_str(), Ok("3.0"));
        let me = fmi3InstantiateModelExchange(
            c"me".as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            env,
            Some(record as fmi3LogMessage),
        );
        assert!(me.is_null(), "no model exchange");
        let se = fmi3InstantiateScheduledExecution(
            c"se".as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            env,
            Some(record as fmi3LogMessage),
            ptr::null(),
            ptr::null(),
            ptr::null(),
        );
        assert!(se.is_null(), "no scheduled execution");
    }
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(
        lines[0].contains("fmi3InstantiateModelExchange: this FMU implements co-simulation only")
    );
    assert!(lines[1]
        .contains("fmi3InstantiateScheduledExecution: this FMU implements co-simulation only"));
    3
}
