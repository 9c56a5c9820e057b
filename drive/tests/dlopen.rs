//! The drive FMU's shared library as an importer sees it: exactly the 34 `fmi2*` symbols
//! (`nm -D --defined-only`), `dlopen`/`dlsym`, the committed XML's GUID accepted, a speed
//! set-point, steps, the torque output. Library: `DRIVE_FMU=path/DcMotorDrive.fmu`
//! (tests/run_all.sh sets it; the .so is extracted), else this profile's cdylib.

#![cfg(unix)] // dlopen, nm: a Unix test

use std::ffi::{c_void, CStr, CString};
use std::io::Read;
use std::path::PathBuf;

use dc_motor_drive::table::by_name;
use fmi2::types::*;

fn library() -> PathBuf {
    static PATH: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    PATH.get_or_init(|| {
        if let Some(fmu) = std::env::var_os("DRIVE_FMU") {
            let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
            let mut xml = String::new();
            zip.by_name("modelDescription.xml")
                .unwrap()
                .read_to_string(&mut xml)
                .unwrap();
            assert_eq!(
                xml,
                dc_motor_drive::description::model_description(),
                "packed XML is current"
            );
            let mut so = Vec::new();
            zip.by_name("binaries/linux64/DcMotorDrive.so")
                .unwrap()
                .read_to_end(&mut so)
                .unwrap();
            let dir = std::env::temp_dir().join(format!("drive_fmu_dlopen_{}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            let path = dir.join("DcMotorDrive.so");
            std::fs::write(&path, so).unwrap();
            return path;
        }
        let exe = std::env::current_exe().unwrap();
        let so = exe
            .parent()
            .unwrap()
            .parent()
            .unwrap()
            .join("libdc_motor_drive.so");
        assert!(so.exists(), "{} missing", so.display());
        so
    })
    .clone()
}

#[test]
fn exports_exactly_the_34_fmi2_functions() {
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library())
        .output()
        .expect("nm (binutils) runs");
    assert!(out.status.success());
    let mut defined: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .collect();
    defined.sort();
    defined.dedup();
    assert_eq!(defined.len(), 34, "{defined:?}");
    assert!(defined.iter().all(|s| s.starts_with("fmi2")), "{defined:?}");
    for s in [
        "fmi2Instantiate",
        "fmi2DoStep",
        "fmi2GetReal",
        "fmi2SetReal",
        "fmi2GetStringStatus",
    ] {
        assert!(defined.iter().any(|d| d == s), "{s}");
    }
}

unsafe extern "C" fn quiet(_: *mut c_void, _: fmi2String, _: Status, _: fmi2String, _: fmi2String) {
}
type VariadicLogger =
    unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String, ...);
type FixedLogger = unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String);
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
type Reals = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> Status;
type SetReals = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> Status;
type Free = unsafe extern "C" fn(fmi2Component);

#[test]
fn dlopen_instantiate_set_point_and_step() {
    let path = CString::new(library().to_str().unwrap()).unwrap();
    let xml = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml"),
    )
    .unwrap();
    let i = xml.find("guid=\"").unwrap() + 6;
    let guid = CString::new(&xml[i..i + xml[i..].find('"').unwrap()]).unwrap();
    // SAFETY (all calls below): symbols of the FMI 2.0 API with their C signatures, arguments
    // following the FMI calling contract.
    unsafe {
        let h = libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
        assert!(!h.is_null(), "{:?}", CStr::from_ptr(libc::dlerror()));
        let sym = |n: &str| {
            let c = CString::new(n).unwrap();
            let p = libc::dlsym(h, c.as_ptr());
            assert!(!p.is_null(), "dlsym {n}");
            p
        };
        let inst: Instantiate = std::mem::transmute(sym("fmi2Instantiate"));
        let setup: Setup = std::mem::transmute(sym("fmi2SetupExperiment"));
        let enter: Simple = std::mem::transmute(sym("fmi2EnterInitializationMode"));
        let exit: Simple = std::mem::transmute(sym("fmi2ExitInitializationMode"));
        let step: DoStep = std::mem::transmute(sym("fmi2DoStep"));
        let get: Reals = std::mem::transmute(sym("fmi2GetReal"));
        let set: SetReals = std::mem::transmute(sym("fmi2SetReal"));
        let free: Free = std::mem::transmute(sym("fmi2FreeInstance"));
        let fixed: FixedLogger = quiet;
        let cb = fmi2CallbackFunctions {
            logger: Some(std::mem::transmute::<FixedLogger, VariadicLogger>(fixed)),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let wrong = c"{00000000-0000-0000-0000-000000000000}";
        assert!(inst(
            c"d".as_ptr(),
            fmi2CoSimulation,
            wrong.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0
        )
        .is_null());
        let c = inst(
            c"d".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), Status::OK);
        assert_eq!(enter(c), Status::OK);
        let sp = by_name("speed.setpoint").unwrap().spec.vr;
        assert_eq!(set(c, &sp, 1, &50.0), Status::OK);
        assert_eq!(exit(c), Status::OK);
        for k in 0..5 {
            assert_eq!(step(c, k as f64 * 1e-3, 1e-3, 1), Status::OK);
        }
        let tq = by_name("shaft.torque").unwrap().spec.vr;
        let mut x = f64::NAN;
        assert_eq!(get(c, &tq, 1, &mut x), Status::OK);
        // the speed error of 50 rad/s saturates the torque reference: the current has settled
        // at the limit after 5 ms (current loop 0.23 ms)
        assert!((x - 30.0).abs() < 0.05, "{x}");
        free(c);
        libc::dlclose(h);
    }
}
