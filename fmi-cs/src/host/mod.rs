//! The importer's side, for tests and benchmarks: one driver that calls an FMU's C functions
//! of either standard, in process (the functions of [`crate::export_fmi2!`] /
//! [`crate::export_fmi3!`], through [`host_api!`](crate::host_api)) or from a shared library
//! (`dlopen`, [`Api::load`]). [`Session`] offers one set of calls for both standards (the
//! experiment goes to `fmi2SetupExperiment` or `fmi3EnterInitializationMode`, reals to
//! `fmi2GetReal` or `fmi3GetFloat64`, ...), so that one test runs against both ABIs.
//!
//! All `unsafe` here is the importer's half of the FMI boundary: calls through function
//! pointers whose C signatures the FMI headers define.

#![allow(clippy::missing_safety_doc, clippy::type_complexity)]

use std::ffi::{c_void, CStr, CString};
use std::os::raw::{c_char, c_int};
use std::path::Path;
use std::ptr;
use std::sync::Mutex;

use super::description::Standard;
use super::types::{fmi2CallbackFunctions, Status};
use super::types3::fmi3LogMessage;

pub(crate) type C = *mut c_void;
pub(crate) type Str = *const c_char;

/// The FMI 2.0 functions the driver calls.
#[derive(Clone, Copy)]
pub struct Fmi2Fns {
    pub instantiate:
        unsafe extern "C" fn(Str, c_int, Str, Str, *const fmi2CallbackFunctions, c_int, c_int) -> C,
    pub free: unsafe extern "C" fn(C),
    pub setup: unsafe extern "C" fn(C, c_int, f64, f64, c_int, f64) -> Status,
    pub enter: unsafe extern "C" fn(C) -> Status,
    pub exit: unsafe extern "C" fn(C) -> Status,
    pub terminate: unsafe extern "C" fn(C) -> Status,
    pub reset: unsafe extern "C" fn(C) -> Status,
    pub get_real: unsafe extern "C" fn(C, *const u32, usize, *mut f64) -> Status,
    pub set_real: unsafe extern "C" fn(C, *const u32, usize, *const f64) -> Status,
    pub get_integer: unsafe extern "C" fn(C, *const u32, usize, *mut c_int) -> Status,
    pub set_integer: unsafe extern "C" fn(C, *const u32, usize, *const c_int) -> Status,
    pub get_boolean: unsafe extern "C" fn(C, *const u32, usize, *mut c_int) -> Status,
    pub set_boolean: unsafe extern "C" fn(C, *const u32, usize, *const c_int) -> Status,
    pub get_string: unsafe extern "C" fn(C, *const u32, usize, *mut Str) -> Status,
    pub set_string: unsafe extern "C" fn(C, *const u32, usize, *const Str) -> Status,
    pub get_state: unsafe extern "C" fn(C, *mut C) -> Status,
    pub set_state: unsafe extern "C" fn(C, C) -> Status,
    pub free_state: unsafe extern "C" fn(C, *mut C) -> Status,
    pub state_size: unsafe extern "C" fn(C, C, *mut usize) -> Status,
    pub serialize: unsafe extern "C" fn(C, C, *mut c_char, usize) -> Status,
    pub deserialize: unsafe extern "C" fn(C, *const c_char, usize, *mut C) -> Status,
    pub do_step: unsafe extern "C" fn(C, f64, f64, c_int) -> Status,
    pub set_debug_logging: unsafe extern "C" fn(C, c_int, usize, *const Str) -> Status,
    pub cancel_step: unsafe extern "C" fn(C) -> Status,
    pub get_status: unsafe extern "C" fn(C, c_int, *mut Status) -> Status,
    pub get_real_status: unsafe extern "C" fn(C, c_int, *mut f64) -> Status,
    pub get_integer_status: unsafe extern "C" fn(C, c_int, *mut c_int) -> Status,
    pub get_boolean_status: unsafe extern "C" fn(C, c_int, *mut c_int) -> Status,
    pub get_string_status: unsafe extern "C" fn(C, c_int, *mut Str) -> Status,
    pub get_directional_derivative: unsafe extern "C" fn(
        C,
        *const u32,
        usize,
        *const u32,
        usize,
        *const f64,
        *mut f64,
    ) -> Status,
}

/// The FMI 3.0 functions the driver calls.
#[derive(Clone, Copy)]
pub struct Fmi3Fns {
    pub instantiate: unsafe extern "C" fn(
        Str,
        Str,
        Str,
        u8,
        u8,
        u8,
        u8,
        *const u32,
        usize,
        C,
        Option<fmi3LogMessage>,
        *const c_void,
    ) -> C,
    pub free: unsafe extern "C" fn(C),
    pub enter: unsafe extern "C" fn(C, u8, f64, f64, u8, f64) -> Status,
    pub exit: unsafe extern "C" fn(C) -> Status,
    pub terminate: unsafe extern "C" fn(C) -> Status,
    pub reset: unsafe extern "C" fn(C) -> Status,
    pub get_float64: unsafe extern "C" fn(C, *const u32, usize, *mut f64, usize) -> Status,
    pub set_float64: unsafe extern "C" fn(C, *const u32, usize, *const f64, usize) -> Status,
    pub get_int32: unsafe extern "C" fn(C, *const u32, usize, *mut i32, usize) -> Status,
    pub set_int32: unsafe extern "C" fn(C, *const u32, usize, *const i32, usize) -> Status,
    pub get_boolean: unsafe extern "C" fn(C, *const u32, usize, *mut u8, usize) -> Status,
    pub set_boolean: unsafe extern "C" fn(C, *const u32, usize, *const u8, usize) -> Status,
    pub get_string: unsafe extern "C" fn(C, *const u32, usize, *mut Str, usize) -> Status,
    pub set_string: unsafe extern "C" fn(C, *const u32, usize, *const Str, usize) -> Status,
    pub get_state: unsafe extern "C" fn(C, *mut C) -> Status,
    pub set_state: unsafe extern "C" fn(C, C) -> Status,
    pub free_state: unsafe extern "C" fn(C, *mut C) -> Status,
    pub state_size: unsafe extern "C" fn(C, C, *mut usize) -> Status,
    pub serialize: unsafe extern "C" fn(C, C, *mut u8, usize) -> Status,
    pub deserialize: unsafe extern "C" fn(C, *const u8, usize, *mut C) -> Status,
    pub do_step:
        unsafe extern "C" fn(C, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> Status,
    pub set_debug_logging: unsafe extern "C" fn(C, u8, usize, *const Str) -> Status,
    pub enter_event_mode: unsafe extern "C" fn(C) -> Status,
    pub get_directional_derivative: unsafe extern "C" fn(
        C,
        *const u32,
        usize,
        *const u32,
        usize,
        *const f64,
        usize,
        *mut f64,
        usize,
    ) -> Status,
}

/// The functions of one standard.
#[derive(Clone, Copy)]
pub enum Fns {
    Fmi2(Fmi2Fns),
    Fmi3(Fmi3Fns),
}

/// An FMU's functions and, when loaded with `dlopen`, the library handle (closed on drop).
pub struct Api {
    pub fns: Fns,
    handle: Option<*mut c_void>,
}

// SAFETY: the handle is only passed to dlclose on drop; the function pointers are plain code.
unsafe impl Send for Api {}
// SAFETY: as above; calling the functions concurrently on different instances is what FMI allows.
unsafe impl Sync for Api {}

/// `host_api!(path::to::exports, fmi2)` / `host_api!(path::to::exports, fmi3)`: the [`Api`] of
/// the functions an [`export_fmi2!`](crate::export_fmi2) / [`export_fmi3!`](crate::export_fmi3)
/// defined in module `path::to::exports`, called in process.
#[macro_export]
macro_rules! host_api {
    ($($m:ident)::+, fmi2) => {
        $crate::host::Api::in_process($crate::host::Fns::Fmi2($crate::host::Fmi2Fns {
            instantiate: $($m)::+::fmi2Instantiate,
            free: $($m)::+::fmi2FreeInstance,
            setup: $($m)::+::fmi2SetupExperiment,
            enter: $($m)::+::fmi2EnterInitializationMode,
            exit: $($m)::+::fmi2ExitInitializationMode,
            terminate: $($m)::+::fmi2Terminate,
            reset: $($m)::+::fmi2Reset,
            get_real: $($m)::+::fmi2GetReal,
            set_real: $($m)::+::fmi2SetReal,
            get_integer: $($m)::+::fmi2GetInteger,
            set_integer: $($m)::+::fmi2SetInteger,
            get_boolean: $($m)::+::fmi2GetBoolean,
            set_boolean: $($m)::+::fmi2SetBoolean,
            get_string: $($m)::+::fmi2GetString,
            set_string: $($m)::+::fmi2SetString,
            get_state: $($m)::+::fmi2GetFMUstate,
            set_state: $($m)::+::fmi2SetFMUstate,
            free_state: $($m)::+::fmi2FreeFMUstate,
            state_size: $($m)::+::fmi2SerializedFMUstateSize,
            serialize: $($m)::+::fmi2SerializeFMUstate,
            deserialize: $($m)::+::fmi2DeSerializeFMUstate,
            do_step: $($m)::+::fmi2DoStep,
            set_debug_logging: $($m)::+::fmi2SetDebugLogging,
            cancel_step: $($m)::+::fmi2CancelStep,
            get_status: $($m)::+::fmi2GetStatus,
            get_real_status: $($m)::+::fmi2GetRealStatus,
            get_integer_status: $($m)::+::fmi2GetIntegerStatus,
            get_boolean_status: $($m)::+::fmi2GetBooleanStatus,
            get_string_status: $($m)::+::fmi2GetStringStatus,
            get_directional_derivative: $($m)::+::fmi2GetDirectionalDerivative,
        }))
    };
    ($($m:ident)::+, fmi3) => {
        $crate::host::Api::in_process($crate::host::Fns::Fmi3($crate::host::Fmi3Fns {
            instantiate: $($m)::+::fmi3InstantiateCoSimulation,
            free: $($m)::+::fmi3FreeInstance,
            enter: $($m)::+::fmi3EnterInitializationMode,
            exit: $($m)::+::fmi3ExitInitializationMode,
            terminate: $($m)::+::fmi3Terminate,
            reset: $($m)::+::fmi3Reset,
            get_float64: $($m)::+::fmi3GetFloat64,
            set_float64: $($m)::+::fmi3SetFloat64,
            get_int32: $($m)::+::fmi3GetInt32,
            set_int32: $($m)::+::fmi3SetInt32,
            get_boolean: $($m)::+::fmi3GetBoolean,
            set_boolean: $($m)::+::fmi3SetBoolean,
            get_string: $($m)::+::fmi3GetString,
            set_string: $($m)::+::fmi3SetString,
            get_state: $($m)::+::fmi3GetFMUState,
            set_state: $($m)::+::fmi3SetFMUState,
            free_state: $($m)::+::fmi3FreeFMUState,
            state_size: $($m)::+::fmi3SerializedFMUStateSize,
            serialize: $($m)::+::fmi3SerializeFMUState,
            deserialize: $($m)::+::fmi3DeserializeFMUState,
            do_step: $($m)::+::fmi3DoStep,
            set_debug_logging: $($m)::+::fmi3SetDebugLogging,
            enter_event_mode: $($m)::+::fmi3EnterEventMode,
            get_directional_derivative: $($m)::+::fmi3GetDirectionalDerivative,
        }))
    };
}

impl Api {
    /// Functions of this process (see [`host_api!`](crate::host_api)).
    pub fn in_process(fns: Fns) -> Api {
        Api { fns, handle: None }
    }

    pub fn standard(&self) -> Standard {
        match self.fns {
            Fns::Fmi2(_) => Standard::Fmi2,
            Fns::Fmi3(_) => Standard::Fmi3,
        }
    }

    /// `dlopen`s `library` and looks up the functions of `standard`; the error names the
    /// library and the missing symbol.
    #[cfg(unix)]
    pub fn load(library: &Path, standard: Standard) -> Result<Api, String> {
        let path = CString::new(library.to_string_lossy().as_bytes())
            .map_err(|_| format!("{}: path contains NUL", library.display()))?;
        // SAFETY: a NUL-terminated path; dlerror's string is read before any other dl call.
        let h = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if h.is_null() {
            // SAFETY: dlerror returns NULL or a NUL-terminated message.
            let e = unsafe { libc::dlerror() };
            let msg = if e.is_null() {
                String::new()
            } else {
                // SAFETY: non-NULL, NUL-terminated.
                unsafe { CStr::from_ptr(e) }.to_string_lossy().into_owned()
            };
            return Err(format!("{}: dlopen failed: {msg}", library.display()));
        }
        let sym = |name: &str| -> Result<*mut c_void, String> {
            let c = CString::new(name).expect("no NUL in FMI names");
            // SAFETY: a live handle and a NUL-terminated name.
            let p = unsafe { libc::dlsym(h, c.as_ptr()) };
            if p.is_null() {
                Err(format!("{}: symbol {name} not exported", library.display()))
            } else {
                Ok(p)
            }
        };
        macro_rules! f {
            ($name:literal) => {
                // SAFETY: the symbol is the FMI function of that name, whose C signature the
                // field's type spells out (fmi2FunctionTypes.h / fmi3FunctionTypes.h).
                unsafe { std::mem::transmute::<*mut c_void, _>(sym($name)?) }
            };
        }
        let fns = (|| -> Result<Fns, String> {
            Ok(match standard {
                Standard::Fmi2 => Fns::Fmi2(Fmi2Fns {
                    instantiate: f!("fmi2Instantiate"),
                    free: f!("fmi2FreeInstance"),
                    setup: f!("fmi2SetupExperiment"),
                    enter: f!("fmi2EnterInitializationMode"),
                    exit: f!("fmi2ExitInitializationMode"),
                    terminate: f!("fmi2Terminate"),
                    reset: f!("fmi2Reset"),
                    get_real: f!("fmi2GetReal"),
                    set_real: f!("fmi2SetReal"),
                    get_integer: f!("fmi2GetInteger"),
                    set_integer: f!("fmi2SetInteger"),
                    get_boolean: f!("fmi2GetBoolean"),
                    set_boolean: f!("fmi2SetBoolean"),
                    get_string: f!("fmi2GetString"),
                    set_string: f!("fmi2SetString"),
                    get_state: f!("fmi2GetFMUstate"),
                    set_state: f!("fmi2SetFMUstate"),
                    free_state: f!("fmi2FreeFMUstate"),
                    state_size: f!("fmi2SerializedFMUstateSize"),
                    serialize: f!("fmi2SerializeFMUstate"),
                    deserialize: f!("fmi2DeSerializeFMUstate"),
                    do_step: f!("fmi2DoStep"),
                    set_debug_logging: f!("fmi2SetDebugLogging"),
                    cancel_step: f!("fmi2CancelStep"),
                    get_status: f!("fmi2GetStatus"),
                    get_real_status: f!("fmi2GetRealStatus"),
                    get_integer_status: f!("fmi2GetIntegerStatus"),
                    get_boolean_status: f!("fmi2GetBooleanStatus"),
                    get_string_status: f!("fmi2GetStringStatus"),
                    get_directional_derivative: f!("fmi2GetDirectionalDerivative"),
                }),
                Standard::Fmi3 => Fns::Fmi3(Fmi3Fns {
                    instantiate: f!("fmi3InstantiateCoSimulation"),
                    free: f!("fmi3FreeInstance"),
                    enter: f!("fmi3EnterInitializationMode"),
                    exit: f!("fmi3ExitInitializationMode"),
                    terminate: f!("fmi3Terminate"),
                    reset: f!("fmi3Reset"),
                    get_float64: f!("fmi3GetFloat64"),
                    set_float64: f!("fmi3SetFloat64"),
                    get_int32: f!("fmi3GetInt32"),
                    set_int32: f!("fmi3SetInt32"),
                    get_boolean: f!("fmi3GetBoolean"),
                    set_boolean: f!("fmi3SetBoolean"),
                    get_string: f!("fmi3GetString"),
                    set_string: f!("fmi3SetString"),
                    get_state: f!("fmi3GetFMUState"),
                    set_state: f!("fmi3SetFMUState"),
                    free_state: f!("fmi3FreeFMUState"),
                    state_size: f!("fmi3SerializedFMUStateSize"),
                    serialize: f!("fmi3SerializeFMUState"),
                    deserialize: f!("fmi3DeserializeFMUState"),
                    do_step: f!("fmi3DoStep"),
                    set_debug_logging: f!("fmi3SetDebugLogging"),
                    enter_event_mode: f!("fmi3EnterEventMode"),
                    get_directional_derivative: f!("fmi3GetDirectionalDerivative"),
                }),
            })
        })();
        match fns {
            Ok(fns) => Ok(Api {
                fns,
                handle: Some(h),
            }),
            Err(e) => {
                // SAFETY: the handle from dlopen, closed once.
                unsafe { libc::dlclose(h) };
                Err(e)
            }
        }
    }

    /// A raw symbol of a `dlopen`ed library (NULL in process or when missing).
    #[cfg(unix)]
    pub fn symbol(&self, name: &str) -> *mut c_void {
        let (Some(h), Ok(c)) = (self.handle, CString::new(name)) else {
            return ptr::null_mut();
        };
        // SAFETY: a live handle and a NUL-terminated name.
        unsafe { libc::dlsym(h, c.as_ptr()) }
    }

    /// A new instance named `name` with the GUID / instantiation token `token` and the given
    /// resource location (FMI 2 URI / FMI 3 path), debug logging off (errors and warnings are
    /// logged all the same); `None` when the FMU refuses.
    pub fn instantiate(
        &self,
        name: &str,
        token: &str,
        resources: Option<&str>,
    ) -> Option<Session<'_>> {
        self.try_instantiate(name, token, resources).ok()
    }

    /// As [`Self::instantiate`]; a refusal gives the lines the FMU logged while refusing.
    pub fn try_instantiate(
        &self,
        name: &str,
        token: &str,
        resources: Option<&str>,
    ) -> Result<Session<'_>, Vec<String>> {
        let log = Box::new(Mutex::new(Vec::new()));
        let env = (&*log as *const Mutex<Vec<String>>)
            .cast_mut()
            .cast::<c_void>();
        let nul = |what: &str| vec![format!("{what} contains NUL")];
        let name = CString::new(name).map_err(|_| nul("name"))?;
        let token = CString::new(token).map_err(|_| nul("token"))?;
        let res = resources.map(|r| CString::new(r).expect("no NUL"));
        let res_ptr = res.as_ref().map_or(ptr::null(), |r| r.as_ptr());
        // SAFETY: valid C strings and callbacks; `log` outlives the instance (the session
        // frees the instance before dropping it).
        let c = unsafe {
            match self.fns {
                Fns::Fmi2(f) => {
                    let cb = fmi2CallbackFunctions {
                        logger: Some(std::mem::transmute::<
                            unsafe extern "C" fn(C, Str, Status, Str, Str),
                            unsafe extern "C" fn(C, Str, Status, Str, Str, ...),
                        >(record2)),
                        allocateMemory: None,
                        freeMemory: None,
                        stepFinished: None,
                        componentEnvironment: env,
                    };
                    (f.instantiate)(name.as_ptr(), 1, token.as_ptr(), res_ptr, &cb, 0, 0)
                }
                Fns::Fmi3(f) => (f.instantiate)(
                    name.as_ptr(),
                    token.as_ptr(),
                    res_ptr,
                    0,
                    0,
                    0,
                    0,
                    ptr::null(),
                    0,
                    env,
                    Some(record3),
                    ptr::null(),
                ),
            }
        };
        if c.is_null() {
            return Err(log.lock().map(|l| l.clone()).unwrap_or_default());
        }
        Ok(Session::new(self, c, log))
    }
}

impl Drop for Api {
    fn drop(&mut self) {
        #[cfg(unix)]
        if let Some(h) = self.handle {
            // SAFETY: the handle from dlopen, closed once; no instance outlives the Api.
            unsafe { libc::dlclose(h) };
        }
    }
}

/// The FMI 2 logger (called without variadic arguments: the FMU doubles every `%` of the
/// message, a printf format, which is undone here).
unsafe extern "C" fn record2(env: C, _name: Str, status: Status, category: Str, message: Str) {
    // SAFETY: `env` is the session's log, alive while the instance is; strings NUL-terminated.
    unsafe { record(env, status, category, message, true) }
}

unsafe extern "C" fn record3(env: C, status: Status, category: Str, message: Str) {
    // SAFETY: as for `record2`.
    unsafe { record(env, status, category, message, false) }
}

unsafe fn record(env: C, status: Status, category: Str, message: Str, printf: bool) {
    if env.is_null() {
        return;
    }
    // SAFETY: per the callers.
    let (log, cat, msg) = unsafe {
        (
            &*env.cast::<Mutex<Vec<String>>>(),
            CStr::from_ptr(category).to_string_lossy(),
            CStr::from_ptr(message).to_string_lossy(),
        )
    };
    let msg = if printf {
        msg.replace("%%", "%")
    } else {
        msg.into_owned()
    };
    let line = format!("{status:?} [{cat}] {msg}");
    if let Ok(mut l) = log.lock() {
        l.push(line);
    }
}

mod library;
mod session;

pub use library::{assert_exports_both_standards, extract_library, test_library};
pub use session::Session;
