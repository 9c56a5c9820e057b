//! The generic bodies of the 34 `extern "C"` functions, and nearly all `unsafe` of the layer.
//! [`crate::export_fmi2`] generates the exported symbols, which only call in here.
//!
//! Every function: checks pointers (NULL with a count > 0 is fmi2Error), converts C data to
//! Rust, runs the safe [`Instance`] method inside `catch_unwind`, and writes results back.
//! The importer's side of the contract (FMI 2.0.5 section 2.1): `c` is NULL or a live
//! instance from `fmi2Instantiate` of this FMU; arrays hold at least the given count; one
//! instance is never called from two threads at the same time.
//!
//! Over 700 lines on purpose: the bodies of all 34 functions of `fmi2Functions.h` and the pointer
//! helpers they share are the FMI 2.0 half of the `unsafe` boundary, kept in one file so that
//! it is reviewed as one.

use std::borrow::Cow;
use std::ffi::CStr;
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use super::cosim::CoSimModel;
use super::instance::{Instance, InstantiateArgs};
use super::logger::LogSink;
use super::machine::{Failure, Function};
use super::state::FmuState;
use super::types::*;

// ----- helpers ----------------------------------------------------------------------------

/// The importer's logger as a [`LogSink`].
struct CLogger {
    logger: unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
    env: fmi2ComponentEnvironment,
}

// SAFETY: `env` is opaque to the FMU and only handed back to the importer's own callback; the
// importer provides both for use from whichever thread calls the instance (libcosim creates
// instances on one thread and steps them on another), and never concurrently.
unsafe impl Send for CLogger {}

impl LogSink for CLogger {
    fn emit(&mut self, instance_name: &CStr, status: Status, category: &CStr, message: &CStr) {
        // SAFETY: the callback and environment come from the importer for this instance. All
        // strings are NUL-terminated and live across the call. `message` is used as a format
        // with every `%` doubled (see `logger::escape_message`), so the callee reads no
        // variadic argument, and none is passed.
        unsafe {
            (self.logger)(
                self.env,
                instance_name.as_ptr(),
                status,
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

/// A C string argument, copied to Rust (`None` for NULL; invalid UTF-8 replaced).
///
/// # Safety
/// `p` is NULL or a NUL-terminated string valid for the duration of the call.
pub(crate) unsafe fn c_str<'a>(p: *const c_char) -> Option<Cow<'a, str>> {
    // SAFETY: per the function contract.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy())
}

pub(crate) fn check_len<T>(n: usize, what: &str) -> Result<(), Failure> {
    let max = isize::MAX as usize / std::mem::size_of::<T>().max(1);
    if n > max {
        return Err(Failure::refused(format!(
            "{what}: count {n} is impossibly large"
        )));
    }
    Ok(())
}

/// An input array of `n` elements; NULL is accepted only for `n = 0`.
///
/// # Safety
/// When `n > 0` and `p` is not NULL, `p` points to `n` initialised `T` valid for `'a`.
pub(crate) unsafe fn in_slice<'a, T>(
    p: *const T,
    n: usize,
    what: &str,
) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(Failure::refused(format!(
            "{what} is NULL but its length is {n}"
        )));
    }
    check_len::<T>(n, what)?;
    // SAFETY: non-NULL, length checked against isize::MAX, contents valid per the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// An output array of `n` elements; NULL is accepted only for `n = 0`.
///
/// # Safety
/// When `n > 0` and `p` is not NULL, `p` points to `n` writable `T` valid for `'a`, not
/// aliased by any other argument.
pub(crate) unsafe fn out_slice<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(Failure::refused(format!(
            "{what} is NULL but its length is {n}"
        )));
    }
    check_len::<T>(n, what)?;
    // SAFETY: non-NULL, length checked, writable and unaliased per the contract. The
    // elements are plain numbers or pointers, so any prior content is a valid `T`.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A single output value.
///
/// # Safety
/// `p` is NULL or valid for writes of one `T`.
pub(crate) unsafe fn write_out<T>(p: *mut T, value: T, what: &str) -> Result<(), Failure> {
    if p.is_null() {
        return Err(Failure::refused(format!("{what} is NULL")));
    }
    // SAFETY: non-NULL and writable per the contract.
    unsafe { p.write(value) };
    Ok(())
}

/// Runs `body` on the instance behind `c` as function `func`: state-table check, status
/// escalation (in [`Instance::call`]) and the panic boundary.
///
/// # Safety
/// `c` is NULL or a live instance of model `M` from [`instantiate`], not used concurrently.
pub(crate) unsafe fn guard<M: CoSimModel>(
    c: fmi2Component,
    func: Function,
    body: impl FnOnce(&mut Instance<M>) -> Result<(), Failure>,
) -> fmi2Status {
    // SAFETY: per the function contract (NULL is handled: no instance, nothing to log to).
    let Some(inst) = (unsafe { c.cast::<Instance<M>>().as_mut() }) else {
        return Status::Error;
    };
    match catch_unwind(AssertUnwindSafe(|| inst.call(func, body))) {
        Ok(Ok(())) => Status::OK,
        Ok(Err(status)) => status,
        Err(payload) => catch_unwind(AssertUnwindSafe(|| inst.panicked(func, &*payload)))
            .unwrap_or(Status::Fatal),
    }
}

/// Stores `bytes` behind an `fmi2FMUstate` slot, reusing the object the slot already holds.
///
/// # Safety
/// `slot` is valid for reads and writes; `*slot` is NULL or an [`FmuState`] from this layer
/// that has not been freed.
pub(crate) unsafe fn store_state(slot: *mut fmi2FMUstate, bytes: Vec<u8>) -> Result<(), Failure> {
    if slot.is_null() {
        return Err(Failure::refused("FMUstate is NULL"));
    }
    // SAFETY: per the function contract.
    unsafe {
        if (*slot).is_null() {
            *slot = Box::into_raw(Box::new(FmuState { bytes })).cast();
        } else {
            (*(*slot).cast::<FmuState>()).bytes = bytes;
        }
    }
    Ok(())
}

/// The state behind an `fmi2FMUstate`.
///
/// # Safety
/// `s` is NULL or an [`FmuState`] from this layer that has not been freed.
pub(crate) unsafe fn state_ref<'a>(s: fmi2FMUstate) -> Result<&'a FmuState, Failure> {
    // SAFETY: per the function contract.
    unsafe { s.cast::<FmuState>().as_ref() }.ok_or_else(|| Failure::refused("FMUstate is NULL"))
}

/// Makes panics silent (the default hook prints to stderr, which an FMU must not do).
/// Idempotent; called by the generated `fmi2Instantiate` outside of test builds. The hook is
/// per shared library, so it affects only this FMU's own code.
pub fn silence_panic_output() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| std::panic::set_hook(Box::new(|_| {})));
}

// ----- the 34 functions -------------------------------------------------------------------

pub fn get_types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> *const c_char {
    VERSION.as_ptr()
}

/// # Safety
/// FMI contract (module docs); `categories` holds `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: CoSimModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetDebugLogging, |inst| {
            let ptrs = in_slice(categories, n, "categories[]")?;
            let mut names = Vec::with_capacity(n);
            for (i, &p) in ptrs.iter().enumerate() {
                names.push(
                    c_str(p).ok_or_else(|| Failure::refused(format!("categories[{i}] is NULL")))?,
                );
            }
            let names: Vec<&str> = names.iter().map(|s| s.as_ref()).collect();
            inst.set_debug_logging(logging_on != fmi2False, &names)
        })
    }
}

/// # Safety
/// String arguments are NULL or NUL-terminated; `functions` is NULL or valid for reads.
pub unsafe fn instantiate<M: CoSimModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `functions` is NULL or a valid struct for the duration of the call; it is
        // copied, so the importer may free it afterwards.
        let functions = unsafe { functions.as_ref() }.copied()?;
        let sink = CLogger {
            logger: functions.logger?,
            env: functions.componentEnvironment,
        };
        // SAFETY: NULL or NUL-terminated per the contract; all three are copied here.
        let (name, guid, resources) =
            unsafe { (c_str(instance_name), c_str(guid), c_str(resource_location)) };
        let args = InstantiateArgs::fmi2(
            name.as_deref(),
            fmu_type,
            guid.as_deref(),
            resources.as_deref(),
            logging_on != fmi2False,
        );
        Instance::<M>::instantiate(args, Some(Box::new(sink) as Box<dyn LogSink>))
    }));
    match made {
        Ok(Some(inst)) => Box::into_raw(Box::new(inst)).cast(),
        _ => ptr::null_mut(),
    }
}

/// # Safety
/// `c` is NULL or a live instance of `M`, which is not used afterwards.
pub unsafe fn free_instance<M: CoSimModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: `c` came from `Box::into_raw` in `instantiate::<M>` and is freed exactly once.
    let inst = unsafe { Box::from_raw(c.cast::<Instance<M>>()) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(inst)));
}

/// # Safety
/// FMI contract (module docs).
pub unsafe fn setup_experiment<M: CoSimModel>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let tol = (tolerance_defined != fmi2False).then_some(tolerance);
    let stop = (stop_time_defined != fmi2False).then_some(stop_time);
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetupExperiment, |i| {
            i.setup_experiment(tol, start_time, stop)
        })
    }
}

/// # Safety
/// FMI contract (module docs).
pub unsafe fn enter_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::EnterInitializationMode, |i| {
            i.enter_initialization()
        })
    }
}

/// # Safety
/// FMI contract (module docs).
pub unsafe fn exit_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::ExitInitializationMode, |i| {
            i.exit_initialization()
        })
    }
}

/// # Safety
/// FMI contract (module docs).
pub unsafe fn terminate<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe { guard::<M>(c, Function::Terminate, |i| i.terminate()) }
}

/// # Safety
/// FMI contract (module docs).
pub unsafe fn reset<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe { guard::<M>(c, Function::Reset, |i| i.reset()) }
}

/// # Safety
/// FMI contract (module docs); `vr` and `value` hold `nvr` elements.
pub unsafe fn get_real<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetReal, |i| {
            i.get_reals(
                in_slice(vr, nvr, "vr[]")?,
                out_slice(value, nvr, "value[]")?,
            )
        })
    }
}

/// # Safety
/// FMI contract (module docs); `vr` and `value` hold `nvr` elements.
pub unsafe fn get_integer<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetInteger, |i| {
            i.get_integers(
                in_slice(vr, nvr, "vr[]")?,
                out_slice(value, nvr, "value[]")?,
            )
        })
    }
}

/// # Safety
/// FMI contract (module docs); `vr` and `value` hold `nvr` elements.
pub unsafe fn get_boolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetBoolean, |i| {
            i.get_booleans(
                in_slice(vr, nvr, "vr[]")?,
                out_slice(value, nvr, "value[]")?,
            )
        })
    }
}

/// The strings stay valid until the next `fmi2GetString` on this instance (or its freeing).
///
/// # Safety
/// FMI contract (module docs); `vr` and `value` hold `nvr` elements.
pub unsafe fn get_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetString, |i| {
            i.get_strings(
                in_slice(vr, nvr, "vr[]")?,
                out_slice(value, nvr, "value[]")?,
            )
        })
    }
}

/// # Safety
/// FMI contract (module docs); `vr` and `value` hold `nvr` elements.
pub unsafe fn set_real<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetReal, |i| {
            i.set_reals(in_slice(vr, nvr, "vr[]")?, in_slice(value, nvr, "value[]")?)
        })
    }
}

/// # Safety
/// FMI contract (module docs); `vr` and `value` hold `nvr` elements.
pub unsafe fn set_integer<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetInteger, |i| {
            i.set_integers(in_slice(vr, nvr, "vr[]")?, in_slice(value, nvr, "value[]")?)
        })
    }
}

/// # Safety
/// FMI contract (module docs); `vr` and `value` hold `nvr` elements.
pub unsafe fn set_boolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetBoolean, |i| {
            i.set_booleans(in_slice(vr, nvr, "vr[]")?, in_slice(value, nvr, "value[]")?)
        })
    }
}

/// # Safety
/// FMI contract (module docs); `vr` and `value` hold `nvr` elements, each value a C string.
pub unsafe fn set_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetString, |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let ptrs = in_slice(value, nvr, "value[]")?;
            let mut owned = Vec::with_capacity(nvr);
            for (i, &p) in ptrs.iter().enumerate() {
                if p.is_null() {
                    return Err(Failure::refused(format!("value[{i}] is NULL")));
                }
                let s = CStr::from_ptr(p).to_str();
                owned.push(s.map_err(|_| Failure::refused(format!("value[{i}] is not UTF-8")))?);
            }
            inst.set_strings(vrs, &owned)
        })
    }
}

/// # Safety
/// FMI contract (module docs); `state` is valid, `*state` NULL or a live state of this FMU.
pub unsafe fn get_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetFMUstate, |i| {
            store_state(state, i.snapshot()?)
        })
    }
}

/// # Safety
/// FMI contract (module docs); `state` is a live state of this FMU.
pub unsafe fn set_fmu_state<M: CoSimModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetFMUstate, |i| {
            i.restore(&state_ref(state)?.bytes)
        })
    }
}

/// # Safety
/// FMI contract (module docs); `state` is NULL or valid, `*state` NULL or a live state.
pub unsafe fn free_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::FreeFMUstate, |_| {
            if !state.is_null() && !(*state).is_null() {
                drop(Box::from_raw((*state).cast::<FmuState>()));
                *state = ptr::null_mut();
            }
            Ok(())
        })
    }
}

/// # Safety
/// FMI contract (module docs); `state` is a live state, `size` writable.
pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SerializedFMUstateSize, |_| {
            write_out(size, state_ref(state)?.bytes.len(), "size")
        })
    }
}

/// # Safety
/// FMI contract (module docs); `state` is a live state, `buffer` holds `size` bytes.
pub unsafe fn serialize_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buffer: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SerializeFMUstate, |_| {
            let bytes = &state_ref(state)?.bytes;
            if size != bytes.len() {
                return Err(Failure::refused(format!(
                    "size = {size}, but the state is {} bytes (see fmi2SerializedFMUstateSize)",
                    bytes.len()
                )));
            }
            let out = out_slice(buffer.cast::<u8>(), size, "serializedState[]")?;
            out.copy_from_slice(bytes);
            Ok(())
        })
    }
}

/// # Safety
/// FMI contract (module docs); `buffer` holds `size` bytes; `state` valid, `*state` NULL or live.
pub unsafe fn deserialize_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    buffer: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::DeSerializeFMUstate, |inst| {
            let bytes = in_slice(buffer.cast::<u8>(), size, "serializedState[]")?;
            inst.decode_state(bytes)?;
            store_state(state, bytes.to_vec())
        })
    }
}

/// Not supported: fmi2Error with a log line.
///
/// # Safety
/// FMI contract (module docs).
pub unsafe fn get_directional_derivative<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetDirectionalDerivative, |i| {
            Err(i.unsupported("providesDirectionalDerivative"))
        })
    }
}

/// Not supported: fmi2Error with a log line.
///
/// # Safety
/// FMI contract (module docs).
pub unsafe fn set_real_input_derivatives<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::SetRealInputDerivatives, |i| {
            Err(i.unsupported("canInterpolateInputs"))
        })
    }
}

/// Not supported: fmi2Error with a log line.
///
/// # Safety
/// FMI contract (module docs).
pub unsafe fn get_real_output_derivatives<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetRealOutputDerivatives, |i| {
            Err(i.unsupported("maxOutputDerivativeOrder > 0"))
        })
    }
}

/// # Safety
/// FMI contract (module docs).
pub unsafe fn do_step<M: CoSimModel>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe { guard::<M>(c, Function::DoStep, |i| i.do_step(t, h)) }
}

/// Always fmi2Error: there is never a step in progress.
///
/// # Safety
/// FMI contract (module docs).
pub unsafe fn cancel_step<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe { guard::<M>(c, Function::CancelStep, |_| Ok(())) }
}

/// # Safety
/// FMI contract (module docs); `value` writable.
pub unsafe fn get_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetStatus, |i| {
            write_out(value, i.status(kind)?, "value")
        })
    }
}

/// # Safety
/// FMI contract (module docs); `value` writable.
pub unsafe fn get_real_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetRealStatus, |i| {
            write_out(value, i.real_status(kind)?, "value")
        })
    }
}

/// # Safety
/// FMI contract (module docs); `value` writable.
pub unsafe fn get_integer_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetIntegerStatus, |i| {
            write_out(value, i.integer_status(kind)?, "value")
        })
    }
}

/// # Safety
/// FMI contract (module docs); `value` writable.
pub unsafe fn get_boolean_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetBooleanStatus, |i| {
            write_out(value, c_int::from(i.boolean_status(kind)?), "value")
        })
    }
}

/// # Safety
/// FMI contract (module docs); `value` writable.
pub unsafe fn get_string_status<M: CoSimModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: per the function contract.
    unsafe {
        guard::<M>(c, Function::GetStringStatus, |i| {
            i.string_status(kind)?;
            write_out(value, ptr::null(), "value")
        })
    }
}
