//! The FMU starts no thread in its host's process: the number of threads of this process
//! (entries of /proc/self/task) is the same after dlopen, after fmi2Instantiate, after
//! initialisation (where the model is assembled and factorised), after 50 communication steps
//! and after fmi2FreeInstance. One test in its own test binary, so that no other test's
//! thread is counted.
//!
//! Which library: `GEARBOX_FMU=path/TwoStageGearbox.fmu` (tests/run_all.sh sets it to the
//! packaged FMU; the .so is extracted from the archive), else this profile's cdylib next to
//! the test binary.

#![cfg(target_os = "linux")]

use std::ffi::{c_void, CStr, CString};
use std::io::Read;
use std::path::PathBuf;

use gearbox::fmi::types::*;
use gearbox::fmu::GUID;

fn library() -> PathBuf {
    if let Some(fmu) = std::env::var_os("GEARBOX_FMU") {
        let file = std::fs::File::open(&fmu).unwrap_or_else(|e| panic!("{fmu:?}: {e}"));
        let mut zip = zip::ZipArchive::new(file).unwrap();
        let mut so = Vec::new();
        zip.by_name("binaries/linux64/TwoStageGearbox.so")
            .unwrap()
            .read_to_end(&mut so)
            .unwrap();
        let dir = std::env::temp_dir().join(format!("gearbox_fmu_threads_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("TwoStageGearbox.so");
        std::fs::write(&path, so).unwrap();
        return path;
    }
    let exe = std::env::current_exe().unwrap();
    exe.parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("libgearbox.so")
}

/// Threads of this process now.
fn threads() -> usize {
    std::fs::read_dir("/proc/self/task")
        .expect("/proc/self/task")
        .count()
}

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Simple = unsafe extern "C" fn(fmi2Component) -> Status;
type Setup = unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> Status;
type Free = unsafe extern "C" fn(fmi2Component);

unsafe extern "C" fn quiet(_: *mut c_void, _: fmi2String, _: Status, _: fmi2String, _: fmi2String) {
}
type VariadicLogger =
    unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String, ...);
type FixedLogger = unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String);

#[test]
fn the_fmu_runs_on_the_calling_thread_only() {
    let path = library();
    let c_path = CString::new(path.to_str().unwrap()).unwrap();
    // SAFETY (all calls below): dlopen/dlsym with valid C strings; the symbols are the FMI 2.0
    // functions with their C signatures, called in the order the standard allows.
    unsafe {
        let h = libc::dlopen(c_path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
        assert!(
            !h.is_null(),
            "dlopen {}: {:?}",
            path.display(),
            CStr::from_ptr(libc::dlerror())
        );
        let sym = |n: &CStr| {
            let p = libc::dlsym(h, n.as_ptr());
            assert!(!p.is_null(), "dlsym {n:?}");
            p
        };
        let inst: Instantiate = std::mem::transmute(sym(c"fmi2Instantiate"));
        let setup: Setup = std::mem::transmute(sym(c"fmi2SetupExperiment"));
        let enter: Simple = std::mem::transmute(sym(c"fmi2EnterInitializationMode"));
        let exit: Simple = std::mem::transmute(sym(c"fmi2ExitInitializationMode"));
        let step: DoStep = std::mem::transmute(sym(c"fmi2DoStep"));
        let reset: Simple = std::mem::transmute(sym(c"fmi2Reset"));
        let free: Free = std::mem::transmute(sym(c"fmi2FreeInstance"));
        let fixed: FixedLogger = quiet;
        let cb = fmi2CallbackFunctions {
            logger: Some(std::mem::transmute::<FixedLogger, VariadicLogger>(fixed)),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let before = threads();
        let guid = CString::new(GUID).unwrap();
        let c = inst(
            c"t".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        let instantiated = threads();
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), Status::OK);
        assert_eq!(enter(c), Status::OK);
        assert_eq!(exit(c), Status::OK);
        let initialised = threads();
        for i in 0..50 {
            assert_eq!(step(c, i as f64 * 1e-3, 1e-3, 1), Status::OK);
        }
        let stepped = threads();
        // a second initialisation after reset builds the model again
        assert_eq!(reset(c), Status::OK);
        assert_eq!(enter(c), Status::OK);
        assert_eq!(exit(c), Status::OK);
        assert_eq!(step(c, 0.0, 1e-3, 1), Status::OK);
        let reinitialised = threads();
        free(c);
        let freed = threads();
        println!(
            "threads: before instantiate {before}, instantiated {instantiated}, initialised \
             {initialised}, after 50 steps {stepped}, after reset + step {reinitialised}, freed {freed}"
        );
        assert_eq!(
            [instantiated, initialised, stepped, reinitialised, freed],
            [before; 5],
            "thread count before instantiate, after instantiate, initialisation, steps, reset, free"
        );
        libc::dlclose(h);
    }
}
