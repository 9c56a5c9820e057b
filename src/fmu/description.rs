//! Generated documents of a system, all from its variable table: `modelDescription.xml`
//! (FMI 2.0.5 section 2.2), `documentation/index.html` and the README's variable table; the
//! functions without a system are the paper's gearbox's.

use super::system::{self, FmuSystem};
use super::table::Table;
pub use crate::fmi::description::doc_real;
use crate::fmi::description::{self, ModelInfo, Standard, UnitDef};
use crate::fmi::Start;

/// The default experiment: the paper's operating point window.
pub const DEFAULT_START_S: f64 = 0.0;
/// s.
pub const DEFAULT_STOP_S: f64 = 1.2;
/// Communication step, s.
pub const DEFAULT_STEP_S: f64 = 1e-3;

/// rad/s -> rpm.
pub const RPM_PER_RAD_S: f64 = 9.549296585513721;

/// Every unit the table may use: SI base exponents `[kg, m, s, A, rad]`.
pub const UNITS: [UnitDef; 20] = [
    UnitDef::si("rad/s", [0, 0, -1, 0, 1]).display("rpm", RPM_PER_RAD_S),
    UnitDef::si("N.m", [1, 2, -2, 0, 0]),
    UnitDef::si("N", [1, 1, -2, 0, 0]),
    UnitDef::si("m", [0, 1, 0, 0, 0]),
    UnitDef::si("m/s2", [0, 1, -2, 0, 0]),
    UnitDef::si("N/m", [1, 0, -2, 0, 0]),
    UnitDef::si("kg", [1, 0, 0, 0, 0]),
    UnitDef::si("kg.m2", [1, 2, 0, 0, 0]),
    UnitDef::si("Pa", [1, -1, -2, 0, 0]),
    UnitDef::si("kg/m3", [1, -3, 0, 0, 0]),
    UnitDef::si("s", [0, 0, 1, 0, 0]),
    UnitDef::si("1/s", [0, 0, -1, 0, 0]),
    UnitDef::si("Hz", [0, 0, -1, 0, 0]),
    UnitDef::si("rad", [0, 0, 0, 0, 1]),
    UnitDef::si("deg", [0, 0, 0, 0, 1]).factor(0.017453292519943295),
    UnitDef::si("J", [1, 2, -2, 0, 0]),
    UnitDef::si("W", [1, 2, -3, 0, 0]),
    UnitDef::si("1", [0, 0, 0, 0, 0]),
    UnitDef::si("N.s/m", [1, 0, -1, 0, 0]),
    UnitDef::si("N.m/rad", [1, 2, -2, 0, -1]),
];

/// What the model descriptions of the paper's gearbox are written from.
pub fn info() -> ModelInfo {
    system::paper().info()
}

/// The units the paper's table uses, in the order of [`UNITS`].
pub fn used_units() -> Vec<&'static UnitDef> {
    info().used_units()
}

/// The FMI 2.0 `modelDescription.xml` of the paper's gearbox.
pub fn model_description() -> String {
    model_description_of(system::paper(), Standard::Fmi2)
}

/// The FMI 3.0 `modelDescription.xml` of the paper's gearbox (same table, same token).
pub fn model_description_fmi3() -> String {
    model_description_of(system::paper(), Standard::Fmi3)
}

/// The `modelDescription.xml` of `sys` in `standard`.
pub fn model_description_of(sys: &'static FmuSystem, standard: Standard) -> String {
    description::model_description(&sys.info(), standard)
}

/// The paper's variable table as Markdown rows (docs).
pub fn markdown_table() -> String {
    description::markdown_table(system::paper().table.specs.iter())
}

fn esc(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

/// A `<pre>` block of the lines (escaped).
fn pre(lines: &[&str]) -> String {
    format!("<pre>{}</pre>\n", esc(&lines.join("\n")))
}

/// Start value of a Real or Integer variable of the table, as f64.
fn start_f64(t: &Table, name: &str) -> f64 {
    match t.by_name(name).and_then(|v| v.spec.start) {
        Some(Start::Real(x)) => x,
        Some(Start::Integer(i)) => f64::from(i),
        _ => panic!("{name}: numeric start value in the table"),
    }
}

/// `a, b and c`.
fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

/// The documentation's sections before the variable table (HTML fragments, well-formed XML).
fn documentation_sections(sys: &'static FmuSystem) -> String {
    let t = &sys.table;
    let id = sys.model_identifier;
    let w = start_f64(t, "input.speed");
    let f: Vec<f64> = sys
        .cycles_per_input_rev
        .iter()
        .map(|c| c * w / std::f64::consts::TAU)
        .collect();
    let fastest = f.iter().copied().fold(0.0, f64::max);
    let ratio = sys.overall_ratio;
    let h = DEFAULT_STEP_S;
    let dt = start_f64(t, "solver.timeStep");
    let each = |suffix: &str| -> Vec<String> {
        sys.meshes.iter().map(|m| format!("{m}.{suffix}")).collect()
    };
    let bold = |v: Vec<String>| -> String {
        v.iter()
            .map(|n| format!("<b>{n}</b>"))
            .collect::<Vec<_>>()
            .join(" / ")
    };
    let input_shaft = &sys.shafts[0].0;
    let with: Vec<String> = sys
        .shafts
        .iter()
        .filter(|(_, s)| *s > 0.0)
        .map(|(n, _)| n.clone())
        .collect();
    let against: Vec<String> = sys
        .shafts
        .iter()
        .filter(|(_, s)| *s < 0.0)
        .map(|(n, _)| n.clone())
        .collect();
    let mut s = String::new();
    s.push_str("<h2>The system</h2>\n<figure>\n");
    s.push_str(&super::schematic::svg(sys));
    // the paper layout's bearing outputs go by position (bearing[i]), a system file's by name
    let items = sys.config.has_items();
    let bearings: Vec<String> = sys
        .config
        .items()
        .bearings
        .iter()
        .enumerate()
        .map(|(i, b)| {
            if items {
                esc(&b.name)
            } else {
                format!("bearing[{}] = {}", i + 1, esc(&b.name))
            }
        })
        .collect();
    let bearing_outputs = if items {
        "bearing.NAME.force, bearing.NAME.acceleration"
    } else {
        "bearing[i].force, bearing[i].acceleration"
    };
    s.push_str(&format!(
        "<figcaption>The system drawn from its system file, every item by its name, lengths and diameters to \
         scale: {} shafts, {} gears, {} meshes ({}), {} bearings ({}); overall ratio {ratio:.4}. Left: the \
         shafts in power-flow order with their sections, gears, bearings and finite-element nodes; right: the \
         housing plane with each shaft's sense of rotation and each mesh's line of action. The inputs act at \
         the driven and the loaded end; bearing outputs ({bearing_outputs}) are taken \
         at the bearing nodes, mesh outputs along each mesh's line of action.</figcaption>\n</figure>\n",
        sys.items[0],
        sys.items[1],
        sys.items[2],
        esc(&sys.meshes.join(", ")),
        sys.items[3],
        bearings.join(", "),
    ));
    if items {
        s.push_str(&super::item_words::items_section(sys));
    }
    s.push_str(&format!(
        "<h2>Sign conventions</h2>\n<ul>\n\
         <li><b>Mesh force</b> ({}, and their step statistics): along the \
         mesh's line of action, <b>positive = compressive</b> contact on the loaded flank. Every mesh is \
         positive under the driving torque. With the default tooth contact (MESH.mesh.contact = backlash) the \
         force is zero while the teeth fly free inside the backlash and negative on the back flank; with \
         linear contact a negative value is a mesh pulling; mesh.contactLoss reports either. The transmission error is the mesh deflection along the same direction (positive = \
         compression).</li>\n\
         <li><b>Rotation senses</b>: external gears reverse the sense: here the {} shaft{} in the sense of the \
         drive{}. Every shaft.*.speed and shaft.*.angle output \
         is positive when its shaft turns the way the drive turns it (so all are positive in normal \
         operation).</li>\n\
         <li><b>Torques</b>: input.torque is positive when it drives (turns the input shaft forward); \
         output.loadTorque is positive when it resists the output shaft's rotation (a brake, a pump); \
         drive.inputTorque is positive when the drive delivers power to the gearbox.</li>\n\
         <li><b>Bearing outputs</b>: force of the bearing on its shaft and acceleration of the shaft node, \
         components along y (v) and z (w), the two transverse axes (x along the shafts).</li>\n\
         <li>Units are SI throughout (rad/s for speeds, with rpm as display unit; N, N.m, m, J, W).</li>\n\
         </ul>\n",
        and_list(&each("meshForce")),
        and_list(&with),
        if with.len() == 1 { " turns" } else { "s turn" },
        if against.is_empty() {
            String::new()
        } else {
            format!(
                ", the {} shaft{} in the other",
                and_list(&against),
                if against.len() == 1 { "" } else { "s" }
            )
        },
    ));
    let (speed, torque) = (
        crate::config::Drive::Speed.code(),
        crate::config::Drive::Torque.code(),
    );
    s.push_str(&format!(
        "<h2>Drive modes and wiring</h2>\n\
         <p>The Integer parameter <code>drive</code> selects how the input shaft is driven: \
         {speed} = speed, {torque} = torque. Both modes take output.loadTorque at the output end.</p>\n\
         <h3>Speed drive (drive = {speed}, the default)</h3>\n\
         <p>The input end follows the prescribed speed input.speed (an ideal speed source: the input end is \
         held torsionally, boundary.torsion = auto gives input_held). drive.inputTorque is the torque the \
         source needs. Use it to run the transmission at an operating point or along a speed profile.</p>\n\
"
    ));
    let results = format!(
        "                            {}  -->  results",
        each("meshForceStepMax").join(", ")
    );
    s.push_str(&pre(&[
        &format!("speed profile (rad/s)  -->  input.speed          {id}"),
        "load model (N.m)       -->  output.loadTorque",
        "                            drive.inputTorque    -->  torque the motor must supply (N.m)",
        &results,
    ]));
    s.push_str(&format!(
        "<h3>Torque drive (drive = {torque})</h3>\n\
         <p>input.torque is applied at the input end and the rotation of the whole train is integrated \
         (boundary.torsion = auto gives inertias: the motor rotor boundary.motorInertia at the input end, \
         the load boundary.loadInertia at the output end); the initial speed is input.speed. Use it with a \
         motor model that closes a speed loop. Example with the DC motor drive FMU (DcMotorDrive): count the \
         rotor inertia once, in the gearbox.</p>\n\
"
    ));
    s.push_str(&pre(&[
        &format!("DcMotorDrive.shaft.torque          -->  {id}.input.torque"),
        &format!("{id}.shaft.{input_shaft}.speed  -->  DcMotorDrive.shaft.speed"),
        "set-point (rad/s)                  -->  DcMotorDrive.speed.setpoint",
        &format!("load model (N.m)                   -->  {id}.output.loadTorque"),
        &format!(
            "parameters: {id}.drive = {torque} (torque), {id}.input.speed = 0 (start at rest),"
        ),
        &format!("            {id}.boundary.motorInertia = DcMotorDrive.motor.inertia"),
    ]));
    if id == super::MODEL_IDENTIFIER {
        s.push_str(
            "<p>With a zero-order hold between the two FMUs this loop is stable for communication steps up to \
             2 ms.</p>\n",
        );
    }
    // the ltca model needs the paper's layout (a system file's meshes refuse it)
    if !sys.config.has_items() {
        s.push_str(&format!(
        "<h2>Tooth contact analysis mesh model: relief and errors</h2>\n\
         <p>With {} = ltca the mesh's stiffness and \
         transmission error come from a loaded tooth contact analysis at the static load of \
         output.loadTorque at initialisation: the secant stiffness and the unloaded transmission error \
         over the gear revolutions the errors repeat in (one mesh cycle for perfect or uniformly \
         modified gears, one gear revolution for errors on one gear, the hunting period for errors on \
         both), looked up in the pinion angle at every step. The typed-in transmission error harmonics \
         are not used then. Per gear (gear.GEAR): \
         tipRelief.* and rootRelief.* (amount in m; start as a roll angle in rad, a diameter in m or a \
         length along the path of contact in m, at most one, none = long relief; shape linear or \
         parabolic), pitchError.grade and pitchError.seed (random single pitch errors within an \
         ISO 1328-1 grade 1 to 12), runout.amount and runout.phase (eccentricity along the line of \
         action, m and rad) and profileSlopeError (m). All default to zero: a perfect involute. An \
         invalid value fails initialisation naming the variable, its value and the rule. Lead crowning \
         and helix modifications are outside this plane spur model. A list of measured pitch errors per \
         tooth is a configuration key only.</p>\n",
        each("mesh.model").join(" or ")
    ));
    }
    let freqs: Vec<String> = sys
        .meshes
        .iter()
        .zip(&f)
        .map(|(m, f)| format!("{f:.1} Hz ({m})"))
        .collect();
    let min_samples = super::step_resolution::MIN_SAMPLES_PER_MESH_PERIOD;
    let longest = 1.0 / (min_samples * fastest);
    s.push_str(&format!(
        "<h2>Sampling the mesh-frequency outputs</h2>\n\
         <p>The mesh forces vary at the mesh frequencies: at the default {:.0} rpm input speed {}, \
         with harmonics up to what the internal step resolves. {} (the largest force within the \
         communication step) and {} (its time mean over the step) are computed over every internal step \
         (solver.timeStep = {dt} s), so they hold the mesh force whatever the communication step: use them \
         for maxima and means (this is logged once per run as information, status fmi2OK, category \
         logCalls). {} are the values at the communication points: samples. With the default step of \
         {} s they sample the fastest mesh {:.1} times per mesh period. A step that gives fewer than \
         {min_samples} samples per period of a mesh (longer than {longest:.3e} s at the default speed) \
         cannot show the mesh cycle at all, and is warned about once per run (category \
         logStatusWarning) with the longest step that does; a shorter step shows the mesh cycle, while \
         harmonics above half the sampling rate still fold into the samples. For spectra, use a \
         communication step of a tenth of the shortest mesh period or less.</p>\n",
        w * RPM_PER_RAD_S,
        and_list(&freqs),
        bold(each("meshForceStepMax")),
        bold(each("meshForceStepMean")),
        and_list(&each("meshForce")),
        h,
        1.0 / (h * fastest),
    ));
    let tunable: Vec<String> = t
        .vars
        .iter()
        .filter(|v| v.spec.variability == crate::fmi::Variability::Tunable)
        .map(|v| format!("<b>{}</b>", esc(v.spec.name)))
        .collect();
    s.push_str(&format!(
        "<h2>Parameters that may change during a run</h2>\n\
         <p>These parameters are tunable: a host may set them between two fmi2DoStep calls, as a \
         fault-injection or what-if study does: {}. A new value is checked when it is set (a \
         negative backlash, a damping that is not finite, a bearing fluctuation not below \
         the bearing stiffness, a Rayleigh frequency pair out of order: fmi2Error with the rule, and \
         nothing changes) and acts from the next fmi2DoStep on; the displacements and velocities \
         carry over. The damping.* values give the Rayleigh coefficients through damping.mode \
         (only the pair of the chosen mode has an effect); a change refactorises the effective \
         matrix once. The backlash acts only while the back flanks are near contact. A saved FMU \
         state (fmi2GetFMUstate, fmi2SerializeFMUstate) holds the values in use and restores \
         them. All other parameters are fixed after fmi2ExitInitializationMode. The same change \
         during a CLI run: gearbox simulate --inputs FILE --set-at TIME:NAME=VALUE.</p>\n",
        tunable.join(", ")
    ));
    s.push_str(&format!(
        "<h2>The system file</h2>\n<p>The archive holds the system it was made from as \
         resources/{}; each instance builds that system when it is instantiated. The same file runs in \
         the command line: gearbox simulate --config FILE.</p>\n",
        system::SYSTEM_FILE
    ));
    s
}

/// The parameters of `table` by variability: (fixed, tunable).
pub fn parameter_variabilities(table: &Table) -> (usize, usize) {
    use crate::fmi::{Causality, Variability};
    let params = table
        .vars
        .iter()
        .filter(|v| v.spec.causality == Causality::Parameter);
    let tunable = params
        .clone()
        .filter(|v| v.spec.variability == Variability::Tunable)
        .count();
    (params.count() - tunable, tunable)
}

/// The highest input speed the default `solver.timeStep` resolves (rpm).
fn default_step_limit_rpm(sys: &FmuSystem) -> f64 {
    super::step_resolution::StepResolution::new(
        start_f64(&sys.table, "solver.timeStep"),
        &sys.cycles_per_input_rev,
    )
    .limit_rpm()
}

/// `documentation/index.html` of the paper's gearbox.
pub fn documentation_html() -> String {
    documentation_html_of(system::paper())
}

/// `documentation/index.html` of `sys`: XHTML-compatible (every element closed, so an XML
/// parser reads it), with the schematic, the conventions, the drive modes, the sampling advice
/// and the variable table; the counts are the table's.
pub fn documentation_html_of(sys: &'static FmuSystem) -> String {
    let (p, i, o) = sys.table.counts();
    let id = sys.model_identifier;
    let (fixed, tunable) = parameter_variabilities(&sys.table);
    let mut s = String::new();
    s.push_str("<!DOCTYPE html>\n<html lang=\"en\" xmlns=\"http://www.w3.org/1999/xhtml\">\n<head>\n<meta charset=\"utf-8\"/>\n");
    s.push_str(&format!("<title>{id} FMU</title>\n"));
    s.push_str("<style>body{font-family:sans-serif;max-width:80em;margin:auto;padding:0 1em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}pre{background:#f6f6f6;padding:6px;overflow-x:auto}figure{margin:0}svg{max-width:100%;height:auto;border:1px solid #ddd}</style>\n");
    s.push_str("</head>\n<body>\n");
    s.push_str(&format!(
        "<h1>{id}: spur gear train of {} meshes (FMI 2.0 Co-Simulation)</h1>\n",
        sys.items[2]
    ));
    s.push_str(&format!("<p>{}</p>\n", esc(sys.summary)));
    s.push_str(&format!(
        "<p>GUID <code>{}</code>, version {}. {p} parameters ({fixed} fixed: they are written onto the \
         configuration and the model is built in fmi2ExitInitializationMode; {tunable} tunable between \
         steps, listed below), {i} inputs (held over each \
         communication step), {o} outputs. Each fmi2DoStep integrates exactly to t + h with internal Newmark \
         steps of solver.timeStep, the last one shortened, on the calling thread (the FMU starts no threads). \
         solver.timeStep is fixed, as the FMU does not know its input speeds to come: when the input speed \
         rises above the speed it resolves ({} steps per period of mesh harmonic {} of the fastest mesh: \
         {:.1} rpm at the default {} s), one warning is logged (category logStatusWarning) naming the step \
         that resolves it, again at each later crossing. \
         FMU states can be got, set and serialised.</p>\n",
        sys.guid,
        env!("CARGO_PKG_VERSION"),
        crate::config::AUTO_STEPS_PER_PERIOD,
        crate::config::AUTO_HARMONIC,
        default_step_limit_rpm(sys),
        doc_real(start_f64(&sys.table, "solver.timeStep")),
    ));
    s.push_str(&documentation_sections(sys));
    s.push_str(&format!(
        "<h2>Default experiment</h2>\n<p>Start {DEFAULT_START_S} s, stop {DEFAULT_STOP_S} s, communication step \
         {DEFAULT_STEP_S} s at the system's operating point, {:.0} rpm input speed and {} N m output torque \
         (the start values of input.speed and output.loadTorque).</p>\n",
        start_f64(&sys.table, "input.speed") * RPM_PER_RAD_S,
        start_f64(&sys.table, "output.loadTorque"),
    ));
    s.push_str("<h2>Variables</h2>\n");
    s.push_str(&description::html_variable_table(sys.table.specs.iter()));
    s.push_str("</body>\n</html>\n");
    s
}
