//! The FMU's shared library as an importer sees it: `dlopen`, `dlsym` of the 34 functions,
//! the exported symbol set (exactly the 34 `fmi2*` names, from `nm -D --defined-only`), the
//! GUID of the committed modelDescription.xml accepted and another refused, a few steps.
//!
//! Which library: `GEARBOX_FMU=path/TwoStageGearbox.fmu` (tests/run_all.sh sets it to the
//! packaged FMU; the .so is extracted from the archive), else this profile's cdylib next to
//! the test binary (`<target>/<profile>/libgearbox.so`).

#![cfg(unix)] // dlopen, nm: a Unix test

use std::ffi::{c_void, CStr, CString};
use std::io::Read;
use std::os::raw::{c_char, c_int};
use std::path::PathBuf;

use gearbox::fmi::types::*;
use gearbox::fmu::table::by_name;

const NAMES: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The library to test, extracted (once per process: the tests run in parallel) when it comes
/// from an .fmu.
fn library() -> PathBuf {
    static PATH: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    PATH.get_or_init(find_library).clone()
}

fn find_library() -> PathBuf {
    if let Some(fmu) = std::env::var_os("GEARBOX_FMU") {
        let file = std::fs::File::open(&fmu).unwrap_or_else(|e| panic!("{fmu:?}: {e}"));
        let mut zip = zip::ZipArchive::new(file).unwrap();
        let mut names: Vec<String> = zip.file_names().map(|n| n.unwrap().to_string()).collect();
        names.sort();
        assert_eq!(
            names,
            [
                "binaries/linux64/TwoStageGearbox.so",
                "documentation/index.html",
                "modelDescription.xml"
            ]
        );
        let mut xml = String::new();
        zip.by_name("modelDescription.xml")
            .unwrap()
            .read_to_string(&mut xml)
            .unwrap();
        assert_eq!(
            xml,
            gearbox::fmu::description::model_description(),
            "packed XML is current"
        );
        let mut so = Vec::new();
        zip.by_name("binaries/linux64/TwoStageGearbox.so")
            .unwrap()
            .read_to_end(&mut so)
            .unwrap();
        let dir = std::env::temp_dir().join(format!("gearbox_fmu_dlopen_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("TwoStageGearbox.so");
        std::fs::write(&path, so).unwrap();
        return path;
    }
    let exe = std::env::current_exe().unwrap();
    let profile_dir = exe.parent().unwrap().parent().unwrap();
    let so = profile_dir.join("libgearbox.so");
    assert!(
        so.exists(),
        "{} missing (cargo builds the cdylib with the tests)",
        so.display()
    );
    so
}

#[test]
fn exports_exactly_the_34_fmi2_functions() {
    let so = library();
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&so)
        .output()
        .expect("nm (binutils) runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut defined: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .collect();
    defined.sort();
    let mut want: Vec<String> = NAMES.iter().map(|s| s.to_string()).collect();
    want.sort();
    assert_eq!(defined, want);
}

struct Lib(*mut c_void);

impl Lib {
    fn open(path: &std::path::Path) -> Lib {
        let c = CString::new(path.to_str().unwrap()).unwrap();
        // SAFETY: a valid C string; RTLD_NOW resolves everything now (fails early).
        let h = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        assert!(!h.is_null(), "dlopen {}: {:?}", path.display(), unsafe {
            CStr::from_ptr(libc::dlerror())
        });
        Lib(h)
    }
    fn sym(&self, name: &str) -> *mut c_void {
        let c = CString::new(name).unwrap();
        // SAFETY: handle from dlopen, valid C string.
        let p = unsafe { libc::dlsym(self.0, c.as_ptr()) };
        assert!(!p.is_null(), "dlsym {name}");
        p
    }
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
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> Status;
type Free = unsafe extern "C" fn(fmi2Component);
type Str = unsafe extern "C" fn() -> *const c_char;

unsafe extern "C" fn quiet(_: *mut c_void, _: fmi2String, _: Status, _: fmi2String, _: fmi2String) {
}
type VariadicLogger =
    unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String, ...);
type FixedLogger = unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String);

fn committed_guid() -> String {
    let xml = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml"),
    )
    .unwrap();
    let i = xml.find("guid=\"").unwrap() + 6;
    xml[i..i + xml[i..].find('"').unwrap()].to_string()
}

#[test]
fn dlopen_instantiate_with_the_xml_guid_and_step() {
    let lib = Lib::open(&library());
    for n in NAMES {
        lib.sym(n);
    }
    // SAFETY (all calls below): symbols of the FMI 2.0 API with their C signatures; the
    // arguments follow the FMI calling contract.
    unsafe {
        let version: Str = std::mem::transmute(lib.sym("fmi2GetVersion"));
        assert_eq!(CStr::from_ptr(version()).to_str().unwrap(), "2.0");
        let platform: Str = std::mem::transmute(lib.sym("fmi2GetTypesPlatform"));
        assert_eq!(CStr::from_ptr(platform()).to_str().unwrap(), "default");
        let inst: Instantiate = std::mem::transmute(lib.sym("fmi2Instantiate"));
        let setup: Setup = std::mem::transmute(lib.sym("fmi2SetupExperiment"));
        let enter: Simple = std::mem::transmute(lib.sym("fmi2EnterInitializationMode"));
        let exit: Simple = std::mem::transmute(lib.sym("fmi2ExitInitializationMode"));
        let step: DoStep = std::mem::transmute(lib.sym("fmi2DoStep"));
        let get: GetReal = std::mem::transmute(lib.sym("fmi2GetReal"));
        let free: Free = std::mem::transmute(lib.sym("fmi2FreeInstance"));
        let fixed: FixedLogger = quiet;
        let cb = fmi2CallbackFunctions {
            logger: Some(std::mem::transmute::<FixedLogger, VariadicLogger>(fixed)),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let wrong = c"{00000000-0000-0000-0000-000000000000}";
        let c = inst(
            c"x".as_ptr(),
            fmi2CoSimulation,
            wrong.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null(), "a wrong GUID is refused");
        let guid = CString::new(committed_guid()).unwrap();
        let c = inst(
            c"x".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null(), "the committed XML's GUID is the binary's");
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), Status::OK);
        assert_eq!(enter(c), Status::OK);
        assert_eq!(exit(c), Status::OK);
        for i in 0..3 {
            assert_eq!(step(c, i as f64 * 1e-3, 1e-3, 1), Status::OK);
        }
        let vr = by_name("stage1.meshForce").unwrap().spec.vr;
        let mut x = f64::NAN;
        assert_eq!(get(c, &vr, 1, &mut x), Status::OK);
        assert!(x.is_finite() && x > 0.0, "{x}");
        free(c);
        let _: c_int = libc::dlclose(lib.0);
    }
}
