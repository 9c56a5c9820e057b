//! The gearbox FMU's own functions (`gearbox::fmu::exports`, the symbols the cdylib exports)
//! through the framework's importer-side driver, one [`Api`] per standard, for the tests that
//! run the same code against FMI 2.0 and FMI 3.0 in process.
//!
//! The system: the paper's gearbox (no resources), or the system file named by the
//! environment variable `GEARBOX_SYSTEM`, laid out as an archive's `resources/system.toml` and
//! given to every instance as its resource location, with its GUID; variable names are looked
//! up in that system's table. So `GEARBOX_SYSTEM=FILE cargo test --test fmi_state_table` runs
//! the state tables on the FMU of FILE.

#![allow(dead_code)]

use std::sync::OnceLock;

use gearbox::fmi::description::Standard;
use gearbox::fmi::host::{Api, Session};
use gearbox::fmi::types::Status;
use gearbox::fmi::{Causality, VarType};
use gearbox::fmu::system::{self, FmuSystem};

/// The system the instances build: `GEARBOX_SYSTEM`'s file, or the paper's gearbox.
pub fn system() -> &'static FmuSystem {
    static SYSTEM: OnceLock<&'static FmuSystem> = OnceLock::new();
    SYSTEM.get_or_init(|| match std::env::var_os("GEARBOX_SYSTEM") {
        None => system::paper(),
        Some(f) => {
            let text =
                std::fs::read_to_string(&f).unwrap_or_else(|e| panic!("GEARBOX_SYSTEM {f:?}: {e}"));
            system::from_text(&text, &f.to_string_lossy(), "GearboxSystem")
                .unwrap_or_else(|e| panic!("GEARBOX_SYSTEM {f:?}: {e}"))
        }
    })
}

/// The resource location of the instances: a folder holding the system file as
/// `system.toml` (`None` for the paper's gearbox).
pub fn resources() -> Option<&'static str> {
    static URI: OnceLock<Option<String>> = OnceLock::new();
    URI.get_or_init(|| {
        std::env::var_os("GEARBOX_SYSTEM")?;
        let dir = std::env::temp_dir().join(format!(
            "gearbox_system_{}_{}",
            std::process::id(),
            system().model_identifier
        ));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(system::SYSTEM_FILE), system().text).unwrap();
        Some(format!("file://{}", dir.display()))
    })
    .as_deref()
}

/// The GUID of the instances' system.
pub fn guid() -> &'static str {
    system().guid
}

/// Both standards, in the order the tests report them.
pub const STANDARDS: [Standard; 2] = [Standard::Fmi2, Standard::Fmi3];

/// The in-process functions of `standard`. The FMU silences panic output process-wide on its
/// first instantiation (an FMU must not write to stderr); the test harness wants to see
/// panics, so that instantiation happens here, once, and the default hook is put back.
pub fn api(standard: Standard) -> &'static Api {
    static APIS: OnceLock<[Api; 2]> = OnceLock::new();
    let apis = APIS.get_or_init(|| {
        let apis = [
            gearbox::fmi::host_api!(gearbox::fmu::exports, fmi2),
            gearbox::fmi::host_api!(gearbox::fmu::exports, fmi3),
        ];
        drop(apis[0].instantiate("hook", guid(), resources()));
        drop(std::panic::take_hook());
        apis
    });
    match standard {
        Standard::Fmi2 => &apis[0],
        Standard::Fmi3 => &apis[1],
    }
}

/// A new instance of the gearbox through `standard`, start values, logging off.
pub fn session(standard: Standard, name: &str) -> Session<'static> {
    api(standard)
        .instantiate(name, guid(), resources())
        .unwrap_or_else(|| panic!("{}: instantiation refused", standard.prefix()))
}

/// A new instance of the gearbox through `standard`, initialised with the start values
/// ([`ByName::init`]).
pub fn initialised(standard: Standard, name: &str) -> Session<'static> {
    let mut s = session(standard, name);
    s.init();
    s
}

/// The value reference of the FMU variable `name` (its XML name). In the FMU of a system
/// file of named items, the paper's names the generic tests use stand for the same kind of
/// row: `stage1.meshForce` for the first mesh's force, `bearing.balls` for the first Integer
/// parameter.
pub fn vr(name: &str) -> u32 {
    let t = &system().table;
    let row = t.by_name(name).or_else(|| match name {
        "stage1.meshForce" => t.by_name(&format!("{}.meshForce", system().meshes[0])),
        "bearing.balls" => t.vars.iter().find(|v| {
            v.spec.causality == Causality::Parameter
                && v.spec.var_type == VarType::Integer
                && !is_choice_code(v)
        }),
        _ => None,
    });
    row.unwrap_or_else(|| panic!("no variable {name}")).spec.vr
}

/// The drive mode's Integer code (1 = speed, 2 = torque) is a choice, not a count: the generic
/// cases that set a count (8 balls, 10 elements) take another Integer parameter.
fn is_choice_code(v: &gearbox::fmu::table::Var) -> bool {
    v.spec.name == "drive"
}

/// The start value of Integer variable `name` of the system's table.
pub fn start_integer(name: &str) -> i32 {
    match system().table.by_vr(vr(name)).and_then(|v| v.spec.start) {
        Some(gearbox::fmi::Start::Integer(i)) => i,
        other => panic!("{name}: start {other:?}"),
    }
}

/// The value references of the outputs of type `ty`, in table order.
pub fn outputs(ty: VarType) -> Vec<u32> {
    system()
        .table
        .vars
        .iter()
        .filter(|v| v.spec.causality == Causality::Output && v.spec.var_type == ty)
        .map(|v| v.spec.vr)
        .collect()
}

/// The gearbox's variables by their XML names on a [`Session`] of either standard. Setters
/// return the status; getters and [`ByName::init`] assert OK (the message holds the standard
/// and the last log line).
pub trait ByName {
    fn set(&mut self, name: &str, x: f64) -> Status;
    fn set_int(&mut self, name: &str, i: i32) -> Status;
    fn set_str(&mut self, name: &str, s: &str) -> Status;
    fn get(&mut self, name: &str) -> f64;
    fn get_bool(&mut self, name: &str) -> bool;
    /// The experiment from 0 s without a stop time, Initialization Mode and its exit.
    fn init(&mut self);
}

impl ByName for Session<'_> {
    fn set(&mut self, name: &str, x: f64) -> Status {
        self.set_reals(&[vr(name)], &[x])
    }
    fn set_int(&mut self, name: &str, i: i32) -> Status {
        self.set_integers(&[vr(name)], &[i])
    }
    fn set_str(&mut self, name: &str, s: &str) -> Status {
        self.set_strings(&[vr(name)], &[s])
    }
    fn get(&mut self, name: &str) -> f64 {
        let mut x = [f64::NAN];
        let st = self.get_reals(&[vr(name)], &mut x);
        ok(self, st, name);
        x[0]
    }
    fn get_bool(&mut self, name: &str) -> bool {
        let mut b = [false];
        let st = self.get_booleans(&[vr(name)], &mut b);
        ok(self, st, name);
        b[0]
    }
    fn init(&mut self) {
        let st = self.enter_initialization(0.0, None);
        ok(self, st, "enter initialisation");
        let st = self.exit_initialization();
        ok(self, st, "exit initialisation");
    }
}

fn ok(s: &Session, st: Status, what: &str) {
    assert_eq!(
        st,
        Status::OK,
        "{} {what}: {}",
        s.standard().prefix(),
        s.last_log()
    );
}

/// `fmi2` / `fmi3` name of a function that both standards have under the same suffix
/// (`"DoStep"` -> `"fmi3DoStep"`).
pub fn fname(standard: Standard, suffix: &str) -> String {
    format!("{}{suffix}", standard.prefix())
}

// ----- variables by role -------------------------------------------------------------------
//
// The tests of the FMI contract (wrong value references and types, out-of-range values, NaN,
// fixed and tunable parameters, diverging runs) pick their variables from the instance's own
// table by what they are, not by the paper's names: so they run on the FMU of any system file
// (`GEARBOX_SYSTEM`). The names follow the table's naming rule (`src/fmu/table.rs`): an item's
// rows carry its name (`gear.pinion1.mass`, `stage.mesh.stiffness`), the paper's shared rows
// none (`bearing.stiffness`, `shaft.density`).

/// Whether the instances build the paper's gearbox (no `GEARBOX_SYSTEM`).
pub fn is_paper() -> bool {
    std::env::var_os("GEARBOX_SYSTEM").is_none()
}

/// `true` (and a line saying why on stderr) when the instances build another system than the
/// paper's: the caller skips `what`, a check of the paper's own numbers or rows.
pub fn skip_unless_paper(what: &str, why: &str) -> bool {
    if is_paper() {
        return false;
    }
    eprintln!("skip on {}: {what}: {why}", system().model_identifier);
    true
}

fn is_param(v: &gearbox::fmu::table::Var) -> bool {
    v.spec.causality == Causality::Parameter
}

/// The parameters of type `ty` whose names start with `prefix` and end with `suffix`, in
/// table order (`params_named(VarType::Real, "gear.", ".mass")`: every gear's mass).
pub fn params_named(ty: VarType, prefix: &str, suffix: &str) -> Vec<&'static str> {
    system()
        .table
        .vars
        .iter()
        .filter(|v| is_param(v) && v.spec.var_type == ty)
        .map(|v| v.spec.name)
        .filter(|n| n.starts_with(prefix) && n.ends_with(suffix))
        .collect()
}

/// The first Real parameter named `prefix...suffix` (the first item's, or the paper's shared
/// row): `first_real("gear.", ".mass")` is the first gear's mass.
pub fn first_real(prefix: &str, suffix: &str) -> &'static str {
    let all = params_named(VarType::Real, prefix, suffix);
    all.first()
        .copied()
        .unwrap_or_else(|| panic!("no Real parameter {prefix}*{suffix}"))
}

/// The last Real parameter named `prefix...suffix` (the last item's).
pub fn last_real(prefix: &str, suffix: &str) -> &'static str {
    let all = params_named(VarType::Real, prefix, suffix);
    all.last()
        .copied()
        .unwrap_or_else(|| panic!("no Real parameter {prefix}*{suffix}"))
}

/// The name of the row bound to output `o`, if the system has it.
pub fn output_name(o: gearbox::fmu::table::Output) -> Option<&'static str> {
    use gearbox::fmu::table::Bind;
    system()
        .table
        .vars
        .iter()
        .find(|v| v.bind == Bind::Output(o))
        .map(|v| v.spec.name)
}

/// The force output of mesh `i` (0-based, in the system's order), if it has that many.
pub fn mesh_force(i: usize) -> Option<&'static str> {
    output_name(gearbox::fmu::table::Output::MeshForce(i))
}

/// Every mesh's force output, in the system's order.
pub fn mesh_forces() -> Vec<&'static str> {
    (0..).map_while(mesh_force).collect()
}

/// The first mesh's name (`stage1` in the paper's gearbox), the prefix of its rows.
pub fn mesh(i: usize) -> &'static str {
    &system().meshes[i]
}

/// The y force output of the last bearing.
pub fn last_bearing_force_y() -> &'static str {
    use gearbox::fmu::table::{Bind, Output};
    system()
        .table
        .vars
        .iter()
        .rev()
        .find(|v| matches!(v.bind, Bind::Output(Output::BearingForce(_, 0))))
        .map(|v| v.spec.name)
        .expect("a bearing force output")
}

/// The first fixed parameter of type `ty` (Integer: the first shaft's element count in a
/// system file, `bearing.balls` in the paper's gearbox).
pub fn fixed_param(ty: VarType) -> &'static str {
    system()
        .table
        .vars
        .iter()
        .find(|v| {
            is_param(v)
                && v.spec.var_type == ty
                && v.spec.variability == gearbox::fmi::Variability::Fixed
                && !is_choice_code(v)
        })
        .map(|v| v.spec.name)
        .unwrap_or_else(|| panic!("no fixed {ty:?} parameter"))
}

/// The start value of Real variable `name`.
pub fn start_real(name: &str) -> f64 {
    match system().table.by_vr(vr(name)).and_then(|v| v.spec.start) {
        Some(gearbox::fmi::Start::Real(x)) => x,
        other => panic!("{name}: start {other:?}"),
    }
}

/// The table's min of variable `name` (as the XML writes it).
pub fn min_of(name: &str) -> f64 {
    system()
        .table
        .by_vr(vr(name))
        .and_then(|v| v.spec.min)
        .unwrap_or_else(|| panic!("{name}: no min"))
}
