//! [`Session`]: one instance of an FMU, called through either standard with the same methods.
//!
//! All `unsafe` here is the importer's half of the FMI boundary: calls through the function
//! pointers of [`super::Fns`], whose C signatures the FMI headers define, on a live instance.

use std::ffi::{c_void, CStr, CString};
use std::os::raw::c_int;
use std::ptr;
use std::sync::Mutex;

use super::{Api, Fns, Str, C};
use crate::description::Standard;
use crate::types::Status;
use crate::VarType;

/// One instance, called through either standard with the same methods.
pub struct Session<'a> {
    api: &'a Api,
    c: C,
    log: Box<Mutex<Vec<String>>>,
}

// SAFETY: FMI instances may move between threads (never used concurrently: `&mut self`).
unsafe impl Send for Session<'_> {}

impl<'a> Session<'a> {
    pub(super) fn new(api: &'a Api, c: C, log: Box<Mutex<Vec<String>>>) -> Session<'a> {
        Session { api, c, log }
    }
}

impl Session<'_> {
    pub fn standard(&self) -> Standard {
        self.api.standard()
    }
    /// The functions of this session's standard (for calls the session does not wrap).
    pub fn fns(&self) -> Fns {
        self.api.fns
    }
    /// Frees the instance now (`fmi2FreeInstance` / `fmi3FreeInstance`; dropping does the same).
    pub fn free(self) {}

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        let owned: Vec<CString> = categories
            .iter()
            .map(|s| CString::new(*s).expect("no NUL"))
            .collect();
        let ptrs: Vec<Str> = owned.iter().map(|s| s.as_ptr()).collect();
        let p = if ptrs.is_empty() {
            ptr::null()
        } else {
            ptrs.as_ptr()
        };
        // SAFETY: a live instance, `ptrs.len()` C strings (or NULL for none).
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.set_debug_logging)(self.c, on.into(), ptrs.len(), p),
                Fns::Fmi3(f) => (f.set_debug_logging)(self.c, on.into(), ptrs.len(), p),
            }
        }
    }

    /// A getter of `ty` for `n` value references with NULL for the value references
    /// (`null_vrs`) and / or the values (`null_values`), the others valid arrays of `n`
    /// elements (value reference 0); for the argument checks.
    pub fn get_null(&mut self, ty: VarType, n: usize, null_vrs: bool, null_values: bool) -> Status {
        let vrs = vec![0u32; n];
        let vp = if null_vrs { ptr::null() } else { vrs.as_ptr() };
        let (mut r, mut i, mut b, mut s) =
            (vec![0.0; n], vec![0; n], vec![0u8; n], vec![ptr::null(); n]);
        macro_rules! out {
            ($v:ident) => {
                if null_values {
                    ptr::null_mut()
                } else {
                    $v.as_mut_ptr()
                }
            };
        }
        // SAFETY: a live instance; every non-NULL array has `n` elements.
        unsafe {
            match (self.api.fns, ty) {
                (Fns::Fmi2(f), VarType::Real) => (f.get_real)(self.c, vp, n, out!(r)),
                (Fns::Fmi2(f), VarType::Integer) => (f.get_integer)(self.c, vp, n, out!(i)),
                (Fns::Fmi2(f), VarType::Boolean) => (f.get_boolean)(self.c, vp, n, out!(i)),
                (Fns::Fmi2(f), VarType::String) => (f.get_string)(self.c, vp, n, out!(s)),
                (Fns::Fmi3(f), VarType::Real) => (f.get_float64)(self.c, vp, n, out!(r), n),
                (Fns::Fmi3(f), VarType::Integer) => (f.get_int32)(self.c, vp, n, out!(i), n),
                (Fns::Fmi3(f), VarType::Boolean) => (f.get_boolean)(self.c, vp, n, out!(b), n),
                (Fns::Fmi3(f), VarType::String) => (f.get_string)(self.c, vp, n, out!(s), n),
            }
        }
    }

    /// A setter of `ty` for `n` value references with NULL arrays as for [`Self::get_null`]
    /// (valid value arrays hold zeros / empty strings).
    pub fn set_null(&mut self, ty: VarType, n: usize, null_vrs: bool, null_values: bool) -> Status {
        let vrs = vec![0u32; n];
        let vp = if null_vrs { ptr::null() } else { vrs.as_ptr() };
        let (r, i, b, s) = (
            vec![0.0; n],
            vec![0; n],
            vec![0u8; n],
            vec![c"".as_ptr(); n],
        );
        macro_rules! inp {
            ($v:ident) => {
                if null_values {
                    ptr::null()
                } else {
                    $v.as_ptr()
                }
            };
        }
        // SAFETY: a live instance; every non-NULL array has `n` elements.
        unsafe {
            match (self.api.fns, ty) {
                (Fns::Fmi2(f), VarType::Real) => (f.set_real)(self.c, vp, n, inp!(r)),
                (Fns::Fmi2(f), VarType::Integer) => (f.set_integer)(self.c, vp, n, inp!(i)),
                (Fns::Fmi2(f), VarType::Boolean) => (f.set_boolean)(self.c, vp, n, inp!(i)),
                (Fns::Fmi2(f), VarType::String) => (f.set_string)(self.c, vp, n, inp!(s)),
                (Fns::Fmi3(f), VarType::Real) => (f.set_float64)(self.c, vp, n, inp!(r), n),
                (Fns::Fmi3(f), VarType::Integer) => (f.set_int32)(self.c, vp, n, inp!(i), n),
                (Fns::Fmi3(f), VarType::Boolean) => (f.set_boolean)(self.c, vp, n, inp!(b), n),
                (Fns::Fmi3(f), VarType::String) => (f.set_string)(self.c, vp, n, inp!(s), n),
            }
        }
    }

    /// `fmi2GetFMUstate` / `fmi3GetFMUState` into `state` (NULL: a new state object, else
    /// overwritten in place).
    pub fn get_state(&mut self, state: &mut *mut std::ffi::c_void) -> Status {
        // SAFETY: a live instance; `state` NULL or a state of this instance.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.get_state)(self.c, state),
                Fns::Fmi3(f) => (f.get_state)(self.c, state),
            }
        }
    }
    /// # Safety
    /// `state` is NULL or a live state object of this instance.
    pub unsafe fn set_state(&mut self, state: *mut std::ffi::c_void) -> Status {
        // SAFETY: per the contract.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.set_state)(self.c, state),
                Fns::Fmi3(f) => (f.set_state)(self.c, state),
            }
        }
    }
    /// # Safety
    /// `*state` is NULL or a live state object of this instance.
    pub unsafe fn free_state(&mut self, state: &mut *mut std::ffi::c_void) -> Status {
        // SAFETY: per the contract.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.free_state)(self.c, state),
                Fns::Fmi3(f) => (f.free_state)(self.c, state),
            }
        }
    }
    /// # Safety
    /// `state` is NULL or a live state object of this instance.
    pub unsafe fn state_size(&mut self, state: *mut std::ffi::c_void, size: &mut usize) -> Status {
        // SAFETY: per the contract.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.state_size)(self.c, state, size),
                Fns::Fmi3(f) => (f.state_size)(self.c, state, size),
            }
        }
    }
    /// Serialises `state` into `buf` (passed with `size`, which may differ from its length
    /// only downwards, to test the size check).
    ///
    /// # Safety
    /// `state` is NULL or a live state object of this instance.
    pub unsafe fn serialize_state(
        &mut self,
        state: *mut std::ffi::c_void,
        buf: &mut [u8],
        size: usize,
    ) -> Status {
        assert!(size <= buf.len());
        // SAFETY: per the contract; `buf` holds at least `size` bytes.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.serialize)(self.c, state, buf.as_mut_ptr().cast(), size),
                Fns::Fmi3(f) => (f.serialize)(self.c, state, buf.as_mut_ptr(), size),
            }
        }
    }
    /// # Safety
    /// `*state` is NULL or a live state object of this instance.
    pub unsafe fn deserialize_state(
        &mut self,
        bytes: &[u8],
        state: &mut *mut std::ffi::c_void,
    ) -> Status {
        // SAFETY: per the contract; `bytes` of its length.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.deserialize)(self.c, bytes.as_ptr().cast(), bytes.len(), state),
                Fns::Fmi3(f) => (f.deserialize)(self.c, bytes.as_ptr(), bytes.len(), state),
            }
        }
    }
    /// The raw instance pointer (for calls the session does not wrap).
    pub fn raw(&self) -> *mut c_void {
        self.c
    }
    /// The log lines so far, `"<status> [<category>] <message>"` (status `OK`, `Warning`, ...
    /// `Error`, the same words for both standards).
    pub fn log(&self) -> Vec<String> {
        self.log.lock().map(|l| l.clone()).unwrap_or_default()
    }
    pub fn last_log(&self) -> String {
        self.log().pop().unwrap_or_default()
    }

    /// The experiment and Initialization Mode: FMI 2 `fmi2SetupExperiment` +
    /// `fmi2EnterInitializationMode`, FMI 3 `fmi3EnterInitializationMode`.
    pub fn enter_initialization(&mut self, start: f64, stop: Option<f64>) -> Status {
        let (sd, st) = (stop.is_some(), stop.unwrap_or(0.0));
        // SAFETY: a live instance of this Api.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => match (f.setup)(self.c, 0, 0.0, start, sd.into(), st) {
                    Status::OK => (f.enter)(self.c),
                    s => s,
                },
                Fns::Fmi3(f) => (f.enter)(self.c, 0, 0.0, start, sd.into(), st),
            }
        }
    }
    pub fn exit_initialization(&mut self) -> Status {
        // SAFETY: a live instance.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.exit)(self.c),
                Fns::Fmi3(f) => (f.exit)(self.c),
            }
        }
    }
    pub fn terminate(&mut self) -> Status {
        // SAFETY: a live instance.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.terminate)(self.c),
                Fns::Fmi3(f) => (f.terminate)(self.c),
            }
        }
    }
    pub fn reset(&mut self) -> Status {
        // SAFETY: a live instance.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.reset)(self.c),
                Fns::Fmi3(f) => (f.reset)(self.c),
            }
        }
    }
    /// One communication step; FMI 3 also returns `lastSuccessfulTime` and checks that the
    /// step was neither early nor asks for events or termination.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        // SAFETY: a live instance, writable outputs.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.do_step)(self.c, t, h, 1),
                Fns::Fmi3(f) => {
                    let (mut ev, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
                    let s = (f.do_step)(self.c, t, h, 1, &mut ev, &mut term, &mut early, &mut last);
                    if s == Status::OK {
                        assert_eq!((ev, term, early), (0, 0, 0), "fmi3DoStep flags");
                        assert_eq!(last, t + h, "fmi3DoStep lastSuccessfulTime");
                    }
                    s
                }
            }
        }
    }
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of the given lengths.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                Fns::Fmi3(f) => {
                    (f.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
                }
            }
        }
    }
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of the given lengths.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()),
                Fns::Fmi3(f) => (f.set_float64)(
                    self.c,
                    vrs.as_ptr(),
                    vrs.len(),
                    values.as_ptr(),
                    values.len(),
                ),
            }
        }
    }
    pub fn get_integers(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of the given lengths.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.get_integer)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                Fns::Fmi3(f) => {
                    (f.get_int32)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
                }
            }
        }
    }
    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of the given lengths.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.set_integer)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()),
                Fns::Fmi3(f) => (f.set_int32)(
                    self.c,
                    vrs.as_ptr(),
                    vrs.len(),
                    values.as_ptr(),
                    values.len(),
                ),
            }
        }
    }
    pub fn get_booleans(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of the given lengths.
        let (s, raw): (Status, Vec<i32>) = unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => {
                    let mut v = vec![7; vrs.len()];
                    (
                        (f.get_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()),
                        v,
                    )
                }
                Fns::Fmi3(f) => {
                    let mut v = vec![7u8; vrs.len()];
                    let s =
                        (f.get_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len());
                    (s, v.into_iter().map(i32::from).collect())
                }
            }
        };
        if s == Status::OK {
            for (o, r) in out.iter_mut().zip(raw) {
                assert!(r == 0 || r == 1, "a boolean is 0 or 1, got {r}");
                *o = r == 1;
            }
        }
        s
    }
    pub fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of the given lengths.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => {
                    let v: Vec<c_int> = values.iter().map(|&b| b.into()).collect();
                    (f.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr())
                }
                Fns::Fmi3(f) => {
                    let v: Vec<u8> = values.iter().map(|&b| b.into()).collect();
                    (f.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len())
                }
            }
        }
    }
    pub fn get_strings(&mut self, vrs: &[u32]) -> Result<Vec<String>, Status> {
        let mut ptrs = vec![ptr::null(); vrs.len()];
        // SAFETY: arrays of the given lengths; the strings are copied before the next call.
        unsafe {
            let s = match self.api.fns {
                Fns::Fmi2(f) => (f.get_string)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_mut_ptr()),
                Fns::Fmi3(f) => (f.get_string)(
                    self.c,
                    vrs.as_ptr(),
                    vrs.len(),
                    ptrs.as_mut_ptr(),
                    ptrs.len(),
                ),
            };
            if s != Status::OK {
                return Err(s);
            }
            assert!(ptrs.iter().all(|p| !p.is_null()), "a NULL string");
            Ok(ptrs
                .iter()
                .map(|&p| CStr::from_ptr(p).to_string_lossy().into_owned())
                .collect())
        }
    }
    pub fn set_strings(&mut self, vrs: &[u32], values: &[&str]) -> Status {
        let owned: Vec<CString> = values
            .iter()
            .map(|s| CString::new(*s).expect("no NUL"))
            .collect();
        let ptrs: Vec<Str> = owned.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: arrays of the given lengths.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.set_string)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()),
                Fns::Fmi3(f) => {
                    (f.set_string)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr(), ptrs.len())
                }
            }
        }
    }

    /// The bytes of the FMU state object `state` (its size, then the serialisation).
    ///
    /// # Safety
    /// `state` is NULL or a live state object of this instance.
    pub unsafe fn serialize(&mut self, state: *mut std::ffi::c_void) -> Result<Vec<u8>, Status> {
        let mut n = 0usize;
        // SAFETY: per the contract.
        let s = unsafe { self.state_size(state, &mut n) };
        if s != Status::OK {
            return Err(s);
        }
        let mut bytes = vec![0u8; n];
        // SAFETY: per the contract; `bytes` holds `n` bytes.
        match unsafe { self.serialize_state(state, &mut bytes, n) } {
            Status::OK => Ok(bytes),
            s => Err(s),
        }
    }

    /// The FMU state, serialised (get, size, serialise, free).
    pub fn save(&mut self) -> Result<Vec<u8>, Status> {
        let mut st: C = ptr::null_mut();
        let s = self.get_state(&mut st);
        if s != Status::OK {
            return Err(s);
        }
        // SAFETY: `st` is the live state just taken, freed once.
        unsafe {
            let bytes = self.serialize(st);
            self.free_state(&mut st);
            bytes
        }
    }

    /// Deserialises `bytes` and sets the state (the state object is freed after).
    pub fn restore(&mut self, bytes: &[u8]) -> Status {
        let mut st: C = ptr::null_mut();
        // SAFETY: a live instance, `bytes` of its length; the state is freed before returning.
        unsafe {
            let (s, set, free) = match self.api.fns {
                Fns::Fmi2(f) => (
                    (f.deserialize)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut st),
                    f.set_state,
                    f.free_state,
                ),
                Fns::Fmi3(f) => (
                    (f.deserialize)(self.c, bytes.as_ptr(), bytes.len(), &mut st),
                    f.set_state,
                    f.free_state,
                ),
            };
            if s != Status::OK {
                return s;
            }
            let s = set(self.c, st);
            free(self.c, &mut st);
            s
        }
    }
}

impl Drop for Session<'_> {
    fn drop(&mut self) {
        // SAFETY: the live instance, freed once, before its log is dropped.
        unsafe {
            match self.api.fns {
                Fns::Fmi2(f) => (f.free)(self.c),
                Fns::Fmi3(f) => (f.free)(self.c),
            }
        }
    }
}
