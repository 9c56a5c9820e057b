//! The generic bodies of the FMI 3.0 Co-Simulation functions (`fmi3Functions.h`), on the same
//! [`Instance`] as FMI 2.0: [`crate::export_fmi3`] generates the exported symbols, which only
//! call in here. Conversions and checks as in [`crate::ffi`] (NULL with a count > 0, counts,
//! the state table of FMI 3, `catch_unwind`); FMI 3 specifics:
//!
//! - `fmi3Boolean` is C `bool` (one byte): read and written as `u8`, any non-zero byte is
//!   true, so a byte from the importer is never an invalid Rust `bool`.
//! - Every variable is a scalar: `nValues` must equal `nValueReferences`.
//! - The FMU has no Event Mode, clocks, configuration mode, intermediate update, directional
//!   or adjoint derivatives and no model-exchange interface: those functions answer fmi3Error
//!   with a log line naming the rule (and change nothing); `fmi3GetNumberOfContinuousStates` and
//!   `fmi3GetNumberOfEventIndicators` answer 0, which is true for a co-simulation FMU.
//! - `fmi3DoStep` integrates the whole step: `earlyReturn`, `eventHandlingNeeded` and
//!   `terminateSimulation` are false and `lastSuccessfulTime` is `t + h`.

use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::cosim::CoSimModel;
use super::description::Standard;
use super::ffi::{c_str, guard, in_slice, out_slice, state_ref, store_state, write_out};
use super::instance::{Instance, InstantiateArgs};
use super::logger::LogSink;
use super::machine::{Failure, Function};
use super::types::{fmi2CoSimulation, Status};
use super::types3::*;

/// The importer's `logMessage` as a [`LogSink`] (FMI 3: the message is plain text).
struct CLogger3 {
    log: fmi3LogMessage,
    env: fmi3InstanceEnvironment,
}

// SAFETY: `env` is opaque to the FMU and only handed back to the importer's own callback,
// which the importer provides for whichever thread calls the instance, never concurrently.
unsafe impl Send for CLogger3 {}

impl LogSink for CLogger3 {
    fn emit(&mut self, _instance_name: &CStr, status: Status, category: &CStr, message: &CStr) {
        // SAFETY: the callback and environment come from the importer for this instance; both
        // strings are NUL-terminated and live across the call.
        unsafe { (self.log)(self.env, status, category.as_ptr(), message.as_ptr()) }
    }
    fn printf_format(&self) -> bool {
        false
    }
}

/// Every variable is a scalar, so an array call carries one value per value reference.
fn check_values(n_values: usize, nvr: usize) -> Result<(), Failure> {
    if n_values != nvr {
        return Err(Failure::refused(format!(
            "nValues = {n_values} does not equal nValueReferences = {nvr}: every variable of this FMU is a scalar"
        )));
    }
    Ok(())
}

pub fn get_version() -> *const c_char {
    VERSION3.as_ptr()
}

/// # Safety
/// FMI contract (see [`crate::ffi`]); `categories` holds `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: CoSimModel>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: the FMI 2 body reads the same arguments (a boolean of another width).
    unsafe { super::ffi::set_debug_logging::<M>(c, i32::from(logging_on != 0), n, categories) }
}

/// # Safety
/// String arguments are NULL or NUL-terminated; `log` is NULL or a valid callback.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: CoSimModel>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required: *const fmi3ValueReference,
    n_required: usize,
    env: fmi3InstanceEnvironment,
    log: Option<fmi3LogMessage>,
    _intermediate_update: *const std::os::raw::c_void,
) -> fmi3Instance {
    let made = catch_unwind(AssertUnwindSafe(|| {
        let sink = log.map(|log| Box::new(CLogger3 { log, env }) as Box<dyn LogSink>);
        // SAFETY: NULL or NUL-terminated per the contract; all three are copied here.
        let (name, token, resources) =
            unsafe { (c_str(instance_name), c_str(token), c_str(resource_path)) };
        let args = InstantiateArgs {
            standard: Standard::Fmi3,
            instance_name: name.as_deref(),
            fmu_type: fmi2CoSimulation,
            guid: token.as_deref(),
            resource_location: resources.as_deref(),
            logging_on: logging_on != 0,
            event_mode_used: event_mode_used != 0,
            required_intermediate: n_required,
        };
        Instance::<M>::instantiate(args, sink)
    }));
    match made {
        Ok(Some(inst)) => Box::into_raw(Box::new(inst)).cast(),
        _ => ptr::null_mut(),
    }
}

/// `fmi3InstantiateModelExchange` / `fmi3InstantiateScheduledExecution`: NULL, after logging
/// why when there is a logger.
///
/// # Safety
/// `log` is NULL or a valid callback.
pub unsafe fn instantiate_other(
    function: &str,
    interface: &str,
    env: fmi3InstanceEnvironment,
    log: Option<fmi3LogMessage>,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(log) = log {
            let mut sink = CLogger3 { log, env };
            let msg = super::logger::to_c_string(&format!(
                "{function}: this FMU implements co-simulation only (no <{interface}> element in modelDescription.xml)"
            ));
            sink.emit(c"", Status::Error, c"logStatusError", &msg);
        }
    }));
    ptr::null_mut()
}

/// # Safety
/// FMI contract.
pub unsafe fn free_instance<M: CoSimModel>(c: fmi3Instance) {
    // SAFETY: the instance is the same object as for FMI 2.
    unsafe { super::ffi::free_instance::<M>(c) }
}

/// `fmi3EnterInitializationMode`: the experiment (FMI 2's `fmi2SetupExperiment`) and the
/// start of initialisation in one call.
///
/// # Safety
/// FMI contract.
pub unsafe fn enter_initialization_mode<M: CoSimModel>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi3Boolean,
    stop_time: f64,
) -> fmi3Status {
    let tol = (tolerance_defined != 0).then_some(tolerance);
    let stop = (stop_time_defined != 0).then_some(stop_time);
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::EnterInitializationMode, |i| {
            i.setup_experiment(tol, start_time, stop)?;
            i.enter_initialization()
        })
    }
}

/// # Safety
/// FMI contract. `func` is one of the argument-less functions of the instance.
pub unsafe fn simple<M: CoSimModel>(c: fmi3Instance, func: Function) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, func, |i| match func {
            Function::ExitInitializationMode => i.exit_initialization(),
            Function::Terminate => i.terminate(),
            Function::Reset => i.reset(),
            // Unsupported functions never pass the state table; nothing else comes here.
            _ => Err(Failure::refused("not available")),
        })
    }
}

/// # Safety
/// FMI contract; `vr` holds `nvr` and `value` `n_values` elements.
pub unsafe fn get_float64<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut f64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetReal, |i| {
            check_values(n_values, nvr)?;
            i.get_reals(
                in_slice(vr, nvr, "valueReferences[]")?,
                out_slice(value, n_values, "values[]")?,
            )
        })
    }
}

/// # Safety
/// FMI contract; `vr` holds `nvr` and `value` `n_values` elements.
pub unsafe fn get_int32<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut i32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetInteger, |i| {
            check_values(n_values, nvr)?;
            i.get_integers(
                in_slice(vr, nvr, "valueReferences[]")?,
                out_slice(value, n_values, "values[]")?,
            )
        })
    }
}

/// # Safety
/// FMI contract; `vr` holds `nvr` and `value` `n_values` elements.
pub unsafe fn get_boolean<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetBoolean, |i| {
            check_values(n_values, nvr)?;
            i.get_booleans_u8(
                in_slice(vr, nvr, "valueReferences[]")?,
                out_slice(value, n_values, "values[]")?,
            )
        })
    }
}

/// The strings stay valid until the next `fmi3GetString` on this instance (or its freeing).
///
/// # Safety
/// FMI contract; `vr` holds `nvr` and `value` `n_values` elements.
pub unsafe fn get_string<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetString, |i| {
            check_values(n_values, nvr)?;
            i.get_strings(
                in_slice(vr, nvr, "valueReferences[]")?,
                out_slice(value, n_values, "values[]")?,
            )
        })
    }
}

/// # Safety
/// FMI contract; `vr` holds `nvr` and `value` `n_values` elements.
pub unsafe fn set_float64<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const f64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetReal, |i| {
            check_values(n_values, nvr)?;
            i.set_reals(
                in_slice(vr, nvr, "valueReferences[]")?,
                in_slice(value, n_values, "values[]")?,
            )
        })
    }
}

/// # Safety
/// FMI contract; `vr` holds `nvr` and `value` `n_values` elements.
pub unsafe fn set_int32<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const i32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetInteger, |i| {
            check_values(n_values, nvr)?;
            i.set_integers(
                in_slice(vr, nvr, "valueReferences[]")?,
                in_slice(value, n_values, "values[]")?,
            )
        })
    }
}

/// # Safety
/// FMI contract; `vr` holds `nvr` and `value` `n_values` elements.
pub unsafe fn set_boolean<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetBoolean, |i| {
            check_values(n_values, nvr)?;
            i.set_booleans(
                in_slice(vr, nvr, "valueReferences[]")?,
                in_slice(value, n_values, "values[]")?,
            )
        })
    }
}

/// # Safety
/// FMI contract; `vr` holds `nvr` and `value` `n_values` elements, each a C string.
pub unsafe fn set_string<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetString, |inst| {
            check_values(n_values, nvr)?;
            let vrs = in_slice(vr, nvr, "valueReferences[]")?;
            let ptrs = in_slice(value, n_values, "values[]")?;
            let mut owned = Vec::with_capacity(nvr);
            for (i, &p) in ptrs.iter().enumerate() {
                if p.is_null() {
                    return Err(Failure::refused(format!("values[{i}] is NULL")));
                }
                let s = CStr::from_ptr(p).to_str();
                owned.push(s.map_err(|_| Failure::refused(format!("values[{i}] is not UTF-8")))?);
            }
            inst.set_strings(vrs, &owned)
        })
    }
}

/// A getter or setter of a type the table does not use (`func` is [`Function::GetUnused`] or
/// [`Function::SetUnused`]): legal where getters / setters are, fmi3OK for no value
/// references, else fmi3Error naming the first one.
///
/// # Safety
/// FMI contract; `vr` holds `nvr` elements.
pub unsafe fn unused_type<M: CoSimModel>(
    c: fmi3Instance,
    func: Function,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    let name = func.name_in(Standard::Fmi3);
    let ty = name
        .trim_start_matches("fmi3Get")
        .trim_start_matches("fmi3Set");
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, func, |_| {
            let vrs = in_slice(vr, nvr, "valueReferences[]")?;
            match vrs.first() {
                None => Ok(()),
                Some(v) => Err(Failure::refused(format!(
                    "value reference {v} is not a {ty} variable: this FMU has no {ty} variables"
                ))),
            }
        })
    }
}

/// A function this FMU never allows (`func` is [`Function::Unsupported`]): fmi3Error with
/// the rule, no state change.
///
/// # Safety
/// FMI contract.
pub unsafe fn unsupported<M: CoSimModel>(c: fmi3Instance, func: Function) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe { guard::<M>(c, func, |_| Ok(())) }
}

/// `fmi3GetNumberOfContinuousStates` / `fmi3GetNumberOfEventIndicators`: 0.
///
/// # Safety
/// FMI contract; `n` is NULL or writable.
pub unsafe fn number_of<M: CoSimModel>(
    c: fmi3Instance,
    func: Function,
    n: *mut usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe { guard::<M>(c, func, |_| write_out(n, 0, "the count")) }
}

/// # Safety
/// FMI contract; `state` is NULL or writable, `*state` NULL or a live state of this layer.
pub unsafe fn get_fmu_state<M: CoSimModel>(
    c: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the state object is the same as for FMI 2.
    unsafe { super::ffi::get_fmu_state::<M>(c, state) }
}

/// # Safety
/// FMI contract; `state` is NULL or a live state of this layer.
pub unsafe fn set_fmu_state<M: CoSimModel>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    // SAFETY: the state object is the same as for FMI 2.
    unsafe { super::ffi::set_fmu_state::<M>(c, state) }
}

/// # Safety
/// FMI contract; `state` is NULL or writable, `*state` NULL or a live state of this layer.
pub unsafe fn free_fmu_state<M: CoSimModel>(
    c: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the state object is the same as for FMI 2.
    unsafe { super::ffi::free_fmu_state::<M>(c, state) }
}

/// # Safety
/// FMI contract; `size` is NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: the state object is the same as for FMI 2.
    unsafe { super::ffi::serialized_fmu_state_size::<M>(c, state, size) }
}

/// # Safety
/// FMI contract; `buffer` holds `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: CoSimModel>(
    c: fmi3Instance,
    state: fmi3FMUState,
    buffer: *mut u8,
    size: usize,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SerializeFMUstate, |_| {
            let bytes = &state_ref(state)?.bytes;
            if size != bytes.len() {
                return Err(Failure::refused(format!(
                    "size = {size}, but the state is {} bytes (see fmi3SerializedFMUStateSize)",
                    bytes.len()
                )));
            }
            out_slice(buffer, size, "serializedState[]")?.copy_from_slice(bytes);
            Ok(())
        })
    }
}

/// # Safety
/// FMI contract; `buffer` holds `size` bytes; `state` as for [`get_fmu_state`].
pub unsafe fn deserialize_fmu_state<M: CoSimModel>(
    c: fmi3Instance,
    buffer: *const u8,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::DeSerializeFMUstate, |inst| {
            let bytes = in_slice(buffer, size, "serializedState[]")?;
            inst.decode_state(bytes)?;
            store_state(state, bytes.to_vec())
        })
    }
}

/// `fmi3DoStep`: the whole step or an error; never early, no events, never asks to stop.
///
/// # Safety
/// FMI contract; the four output pointers are NULL (refused) or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: CoSimModel>(
    c: fmi3Instance,
    t: f64,
    h: f64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut f64,
) -> fmi3Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::DoStep, |i| {
            for (p, what) in [
                (event_handling_needed.is_null(), "eventHandlingNeeded"),
                (terminate_simulation.is_null(), "terminateSimulation"),
                (early_return.is_null(), "earlyReturn"),
                (last_successful_time.is_null(), "lastSuccessfulTime"),
            ] {
                if p {
                    return Err(Failure::refused(format!("{what} is NULL")));
                }
            }
            i.do_step(t, h)?;
            write_out(event_handling_needed, 0, "eventHandlingNeeded")?;
            write_out(terminate_simulation, 0, "terminateSimulation")?;
            write_out(early_return, 0, "earlyReturn")?;
            write_out(
                last_successful_time,
                i.last_successful_time(),
                "lastSuccessfulTime",
            )
        })
    }
}
