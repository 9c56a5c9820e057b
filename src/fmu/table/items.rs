//! The groups of rows per item of the train: per shaft, per gear, per mesh and per bearing
//! (parameters and outputs), named by the item (the naming rule is in [`super`]), bound to the
//! item's configuration keys, worded from its place in the train ("stage 1", "first-stage
//! pinion (input shaft)").

use super::rows::{output, output_integer, Rows};
use super::{Output, Var};
use crate::error::Result;

/// "first", "second", ... ("11th" beyond ten).
pub(super) fn ordinal(n: usize) -> String {
    const WORDS: [&str; 10] = [
        "first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth",
        "tenth",
    ];
    match WORDS.get(n.wrapping_sub(1)) {
        Some(w) => w.to_string(),
        None => format!("{n}th"),
    }
}

/// How the text names mesh `i` (0-based) of name `name`: "stage N" when the mesh is named
/// `stageN` after its place, else "mesh NAME".
pub(super) fn mesh_label(i: usize, name: &str) -> String {
    if name == format!("stage{}", i + 1) {
        format!("stage {}", i + 1)
    } else {
        format!("mesh {name}")
    }
}

/// How the text names a gear by its first mesh: "first-stage pinion" (meshes named by their
/// stage) or "pinion of mesh NAME"; a gear in no mesh is "gear NAME".
pub(super) fn gear_role(gear: &str, first_mesh: Option<(usize, &str, bool)>) -> String {
    match first_mesh {
        Some((i, mesh, pinion)) => {
            let role = if pinion { "pinion" } else { "gear" };
            if mesh == format!("stage{}", i + 1) {
                format!("{}-stage {role}", ordinal(i + 1))
            } else {
                format!("{role} of mesh {mesh}")
            }
        }
        None => format!("gear {gear}"),
    }
}

/// The parameters of one shaft: `shaft.NAME.*`, keys under `key`.
pub(super) fn shaft_parameters(r: &mut Rows, name: &str, key: &str) -> Result<()> {
    let n = format!("shaft.{name}");
    r.push(
        r.real(
            &format!("{n}.length"),
            &format!("{key}.length_m"),
            "m",
            &format!("{name} shaft length"),
        )?
        .min(0.0),
    );
    r.push(
        r.real(
            &format!("{n}.radius"),
            &format!("{key}.radius_m"),
            "m",
            &format!("{name} shaft radius"),
        )?
        .min(0.0),
    );
    r.push(
        r.count(
            &format!("{n}.elements"),
            &format!("{key}.elements"),
            &format!("Number of equal finite elements of the {name} shaft"),
        )?
        .min(1.0)
        .max(crate::model::MAX_SHAFT_ELEMENTS as f64),
    );
    for (j, which) in ["first", "second"].iter().enumerate() {
        r.push(
            r.count_at(
                &format!("{n}.bearingNode[{}]", j + 1),
                &format!("{key}.bearing_nodes"),
                j,
                &format!("Local 1-based node of the {which} bearing of the {name} shaft"),
            )?
            .min(1.0),
        );
    }
    Ok(())
}

/// The parameters of one gear: `gear.NAME.*`, keys under `key`; `what` as the text names it
/// ("first-stage pinion (input shaft)").
pub(super) fn gear_parameters(r: &mut Rows, name: &str, key: &str, what: &str) -> Result<()> {
    let n = format!("gear.{name}");
    r.push(
        r.count(
            &format!("{n}.teeth"),
            &format!("{key}.teeth"),
            &format!("Number of teeth of the {what}"),
        )?
        .min(5.0),
    );
    r.push(
        r.real(
            &format!("{n}.mass"),
            &format!("{key}.mass_kg"),
            "kg",
            &format!("Mass of the {what}"),
        )?
        .min(0.0),
    );
    r.push(
        r.real(
            &format!("{n}.polarInertia"),
            &format!("{key}.polar_inertia_kg_m2"),
            "kg.m2",
            &format!("Polar moment of inertia of the {what}"),
        )?
        .min(0.0),
    );
    r.push(
        r.real(
            &format!("{n}.diametralInertia"),
            &format!("{key}.diametral_inertia_kg_m2"),
            "kg.m2",
            &format!("Diametral moment of inertia of the {what} (Timoshenko shafts only)"),
        )?
        .min(0.0),
    );
    r.push(
        r.count(
            &format!("{n}.node"),
            &format!("{key}.node"),
            &format!("Local 1-based node of the {what} on its shaft"),
        )?
        .min(1.0),
    );
    Ok(())
}

/// The parameters of mesh `i` of name `name`: `NAME.mesh.*` and `NAME.te.*`, keys under
/// `key`, with `harmonics` transmission-error harmonics (at least three); `backlash_m` the
/// backlash as built (the start value when the file leaves it to the ISO/TR 10064-2 rule).
pub(super) fn mesh_parameters(
    r: &mut Rows,
    i: usize,
    (name, key): (&str, &str),
    harmonics: usize,
    backlash_m: f64,
) -> Result<()> {
    let l = mesh_label(i, name);
    let k = |field: &str| format!("{key}.{field}");
    r.push(r.choice(
        &format!("{name}.mesh.model"),
        &k("model"),
        &format!("Mesh stiffness model of {l}: constant, rectangular, iso6336, potential_energy, table or ltca (loaded tooth contact analysis with the relief and errors of the stage's gears)"),
    )?);
    r.push(
        r.real(
            &format!("{name}.mesh.stiffness"),
            &k("stiffness_n_per_m"),
            "N/m",
            &format!("Mean mesh stiffness of {l} (constant and rectangular models)"),
        )?
        .min(0.0),
    );
    r.push(
        r.ratio(
            &format!("{name}.mesh.stiffnessRatio"),
            &k("stiffness_ratio"),
            &format!("Double-contact / single-contact stiffness ratio of {l} (rectangular model)"),
        )?
        .min(1.0),
    );
    r.push(
        r.ratio(
            &format!("{name}.mesh.contactRatio"),
            &k("contact_ratio"),
            &format!("Contact ratio of {l}; 0 = from the gear geometry"),
        )?
        .min(0.0),
    );
    r.push(r.choice(
        &format!("{name}.mesh.tableFile"),
        &k("table_file"),
        &format!("CSV file of the table mesh stiffness model of {l} (relative paths: in the FMU's resources)"),
    )?);
    r.push(r.ratio(
        &format!("{name}.mesh.phase"),
        &k("phase_cycles"),
        &format!("Mesh phase of {l}: position in the mesh cycle at zero pinion angle (fraction of a cycle)"),
    )?);
    r.push(
        r.ratio(
            &format!("{name}.mesh.dampingRatio"),
            &k("damping_ratio"),
            &format!(
                "Mesh damping ratio of {l} (torsional mesh mode of the pair); 0 = none; tunable"
            ),
        )?
        .min(0.0)
        .max(1.0)
        .tunable(),
    );
    for h in 0..harmonics {
        r.push(
            r.real_at(
                &format!("{name}.te.amplitude[{}]", h + 1),
                &k("te_amplitudes_m"),
                h,
                "m",
                &format!(
                    "Transmission error amplitude of the {} mesh harmonic, {l}; tunable",
                    ordinal(h + 1)
                ),
            )?
            .min(0.0)
            .tunable(),
        );
    }
    for h in 0..harmonics {
        r.push(
            r.real_at(
                &format!("{name}.te.phase[{}]", h + 1),
                &k("te_phases_deg"),
                h,
                "deg",
                &format!(
                    "Transmission error phase of the {} mesh harmonic, {l}; tunable",
                    ordinal(h + 1)
                ),
            )?
            .tunable(),
        );
    }
    r.push(r.choice(
        &format!("{name}.mesh.contact"),
        &k("contact"),
        &format!("Tooth contact of {l}: backlash (drive flank, free flight inside the backlash, back flank beyond it), single_flank (the teeth separate, no back flank) or linear (the linear spring that also pulls)"),
    )?);
    r.push(
        r.derived(
            &format!("{name}.mesh.backlash"),
            &k("backlash_m"),
            "m",
            backlash_m,
            &format!("Normal backlash of {l} along the line of action (default: the ISO/TR 10064-2 minimum for these gears; j_n = j_t cos(alpha) from a circumferential backlash j_t); tunable"),
        )?
        .min(0.0)
        .tunable(),
    );
    r.push(
        r.ratio(
            &format!("{name}.mesh.backFlankStiffnessRatio"),
            &k("back_flank_stiffness_ratio"),
            &format!("Back-flank over drive-flank mesh stiffness of {l} (1 = symmetric teeth)"),
        )?
        .min(0.0),
    );
    Ok(())
}

/// The outputs of mesh `i` along its line of action.
pub(super) fn mesh_outputs(i: usize, name: &str) -> [Var; 3] {
    let l = mesh_label(i, name);
    [
        output(
            &format!("{name}.meshForce"),
            Output::MeshForce(i),
            "N",
            &format!("Dynamic mesh force of {l} along its line of action (positive = compressive)"),
        ),
        output(
            &format!("{name}.transmissionError"),
            Output::TransmissionError(i),
            "m",
            &format!(
                "Dynamic transmission error of {l} (mesh deflection along the line of action)"
            ),
        ),
        output(
            &format!("{name}.meshStiffness"),
            Output::MeshStiffness(i),
            "N/m",
            &format!("Current mesh stiffness of {l}"),
        )
        .min(0.0),
    ]
}

/// The step statistics of mesh `i`'s force.
pub(super) fn mesh_step_outputs(i: usize, name: &str) -> [Var; 2] {
    let l = mesh_label(i, name);
    // "the stage-1 mesh force" / "the mesh force of mesh NAME"
    let force = match l.strip_prefix("stage ") {
        Some(n) => format!("stage-{n} mesh force"),
        None => format!("mesh force of {l}"),
    };
    [
        output(
            &format!("{name}.meshForceStepMax"),
            Output::MeshForceStepMax(i),
            "N",
            &format!("Largest {force} over the internal steps of the last communication step"),
        ),
        output(
            &format!("{name}.meshForceStepMean"),
            Output::MeshForceStepMean(i),
            "N",
            &format!("Time mean of the {force} over the last communication step (trapezoidal over the internal steps)"),
        ),
    ]
}

/// The tooth-contact outputs of mesh `i`.
pub(super) fn mesh_contact_outputs(i: usize, name: &str) -> [Var; 3] {
    let l = mesh_label(i, name);
    [
        output_integer(
            &format!("{name}.contactState"),
            Output::ContactState(i),
            &format!("Contact state of {l} at the end of the last step: 1 drive flanks, 0 free flight inside the backlash, -1 back flanks"),
        ),
        output_integer(
            &format!("{name}.impacts"),
            Output::Impacts(i),
            &format!("Tooth impacts of {l} since the start (drive-flank contact made again after a separation, and back-flank hits)"),
        ),
        output(
            &format!("{name}.separationFraction"),
            Output::SeparationFraction(i),
            "1",
            &format!("Fraction of the last communication step that {l} spent without drive-flank contact"),
        ),
    ]
}

/// The outputs of bearing `i` (0-based), named `prefix.*` (`bearing[i+1]` in the paper's
/// layout, `bearing.NAME` in a system file), the text naming it "bearing `label`".
pub(super) fn bearing_outputs(i: usize, prefix: &str, label: &str) -> [Var; 4] {
    let mut out = Vec::with_capacity(4);
    for (a, axis) in ["y (v)", "z (w)"].iter().enumerate() {
        let c = &axis[..1];
        out.push(output(
            &format!("{prefix}.force.{c}"),
            Output::BearingForce(i, a),
            "N",
            &format!("Force of bearing {label} on its shaft, {axis} component"),
        ));
    }
    for (a, axis) in ["y (v)", "z (w)"].iter().enumerate() {
        let c = &axis[..1];
        out.push(output(
            &format!("{prefix}.acceleration.{c}"),
            Output::BearingAcceleration(i, a),
            "m/s2",
            &format!("Acceleration of the shaft node at bearing {label}, {axis} component"),
        ));
    }
    out.try_into().expect("four rows")
}

/// The outputs of shaft `i`: `shaft.NAME.speed` and `.angle`.
pub(super) fn shaft_outputs(i: usize, name: &str) -> [Var; 2] {
    [
        output(
            &format!("shaft.{name}.speed"),
            Output::ShaftSpeed(i),
            "rad/s",
            &format!("Rotational speed of the {name} shaft (magnitude sense of the drive)"),
        )
        .display_unit("rpm"),
        output(
            &format!("shaft.{name}.angle"),
            Output::ShaftAngle(i),
            "rad",
            &format!("Rotation angle of the {name} shaft since the start"),
        ),
    ]
}

/// One relief of a gear (`tipRelief` or `rootRelief`).
fn relief(
    r: &mut Rows,
    n: &str,
    key: &str,
    (fmu, field, kind, place): (&str, &str, &str, &str),
    what: &str,
) -> Result<()> {
    let (n, key) = (format!("{n}.{fmu}"), format!("{key}.{field}"));
    r.push(r.real(&format!("{n}.amount"), &format!("{key}.amount_m"), "m",
        &format!("{kind} of the {what}: material removed {place}, normal to the profile (m; 0 = none; mesh model ltca)"))?.min(0.0));
    r.push(r.real(&format!("{n}.startRollAngle"), &format!("{key}.start_roll_angle_rad"), "rad",
        &format!("{kind} of the {what}: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)"))?.min(0.0));
    r.push(
        r.real(
            &format!("{n}.startDiameter"),
            &format!("{key}.start_diameter_m"),
            "m",
            &format!("{kind} of the {what}: diameter where it starts (m; 0 = not given)"),
        )?
        .min(0.0),
    );
    r.push(
        r.real(
            &format!("{n}.startLength"),
            &format!("{key}.start_length_m"),
            "m",
            &format!(
                "{kind} of the {what}: its length along the path of contact (m; 0 = not given)"
            ),
        )?
        .min(0.0),
    );
    r.push(r.choice(
        &format!("{n}.shape"),
        &format!("{key}.shape"),
        &format!("{kind} of the {what}: linear or parabolic"),
    )?);
    Ok(())
}

/// The tooth relief and manufacturing errors of one gear (`gear.NAME.tipRelief.*`, ...).
pub(super) fn gear_flanks(r: &mut Rows, name: &str, key: &str, what: &str) -> Result<()> {
    let n = format!("gear.{name}");
    relief(
        r,
        &n,
        key,
        ("tipRelief", "tip_relief", "Tip relief", "at the tip"),
        what,
    )?;
    relief(
        r,
        &n,
        key,
        (
            "rootRelief",
            "root_relief",
            "Root relief",
            "at the start of the active profile",
        ),
        what,
    )?;
    let e = format!("{key}.errors");
    r.push(r.count(&format!("{n}.pitchError.grade"), &format!("{e}.accuracy_grade"),
        &format!("Random single pitch errors of the {what} within this ISO 1328-1 accuracy grade (1 to 12; 0 = none; mesh model ltca)"))?);
    r.push(
        r.count(
            &format!("{n}.pitchError.seed"),
            &format!("{e}.random_seed"),
            &format!("Seed of the random pitch errors of the {what}"),
        )?
        .min(0.0),
    );
    r.push(r.real(&format!("{n}.runout.amount"), &format!("{e}.eccentricity_m"), "m",
        &format!("Runout of the {what}: eccentricity of its tooth ring along the line of action, once per revolution (m; mesh model ltca)"))?.min(0.0));
    r.push(r.real(
        &format!("{n}.runout.phase"),
        &format!("{e}.eccentricity_phase_rad"),
        "rad",
        &format!("Phase of the runout of the {what} at zero pinion angle (rad)"),
    )?);
    r.push(r.real(&format!("{n}.profileSlopeError"), &format!("{e}.profile_slope_deviation_m"), "m",
        &format!("Profile slope error of the {what} over the active profile (m; positive = proud at the tip; mesh model ltca)"))?);
    Ok(())
}
