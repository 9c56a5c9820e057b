//! The groups of parameter rows of a system file's items (`[[shafts]]`, `[[gears]]`,
//! `[[bearings]]`, `[[couplings]]`; the meshes share the paper's group, [`super::items`]):
//! each named after its item (`shaft.NAME.*`, `gear.NAME.*`, `bearing.NAME.*`,
//! `coupling.NAME.*`) and bound to the item's key as `--set` addresses it
//! (`shafts.NAME.sections[0].length_m`, `gears.NAME.teeth`, `bearings.NAME.ball_pass.balls`).
//! A key the file leaves out gets a row where the build has a value for it: the file's default
//! (a zero profile shift, a solid section) or the value the build derives (a gear's mass and
//! inertias from its disc), bound so that it is derived again unless set.

use super::rows::Rows;
use crate::config::items::{BearingItem, CouplingItem, GearItem, ShaftItem};
use crate::error::Result;
use crate::model::gear::GearBody;

/// The parameters of one shaft of a system file: each section's length and diameters, the
/// shaft's length where the file gives it, its material and its element rule.
pub(super) fn shaft(r: &mut Rows, s: &ShaftItem) -> Result<()> {
    let (n, key) = (format!("shaft.{}", s.name), format!("shafts.{}", s.name));
    let name = &s.name;
    let count = s.sections.len();
    for j in 0..count {
        let (v, k) = (
            format!("{n}.section[{}]", j + 1),
            format!("{key}.sections[{j}]"),
        );
        let which = format!("section {} of {count} of the {name} shaft", j + 1);
        r.push(
            r.real(
                &format!("{v}.length"),
                &format!("{k}.length_m"),
                "m",
                &format!("Length of {which}, along the axis from the shaft's first end"),
            )?
            .min(0.0),
        );
        r.push(
            r.real(
                &format!("{v}.outerDiameter"),
                &format!("{k}.outer_diameter_m"),
                "m",
                &format!("Outer diameter of {which}"),
            )?
            .min(0.0),
        );
        r.push(
            r.real_or(
                &format!("{v}.innerDiameter"),
                &format!("{k}.inner_diameter_m"),
                "m",
                0.0,
                &format!("Inner diameter of {which} (0 = solid)"),
            )?
            .min(0.0),
        );
    }
    if r.has(&format!("{key}.length_m")) {
        r.push(
            r.real(
                &format!("{n}.length"),
                &format!("{key}.length_m"),
                "m",
                &format!("Length of the {name} shaft (its sections must add up to it)"),
            )?
            .min(0.0),
        );
    }
    let m = format!("{key}.material");
    r.push(
        r.real(
            &format!("{n}.youngsModulus"),
            &format!("{m}.youngs_modulus_pa"),
            "Pa",
            &format!("Young's modulus of the {name} shaft (Timoshenko bending)"),
        )?
        .min(0.0),
    );
    r.push(
        r.real(
            &format!("{n}.shearModulus"),
            &format!("{m}.shear_modulus_pa"),
            "Pa",
            &format!("Shear modulus of the {name} shaft"),
        )?
        .min(0.0),
    );
    r.push(
        r.real(
            &format!("{n}.density"),
            &format!("{m}.density_kg_m3"),
            "kg/m3",
            &format!("Density of the {name} shaft"),
        )?
        .min(0.0),
    );
    r.push(
        r.count(
            &format!("{n}.elements"),
            &format!("{key}.elements"),
            &format!("Equal finite elements over the whole {name} shaft (every item then on a node); 0 = the rule of shaft.{name}.maxElementLength"),
        )?
        .min(0.0)
        .max(crate::model::MAX_SHAFT_ELEMENTS as f64),
    );
    r.push(
        r.real(
            &format!("{n}.maxElementLength"),
            &format!("{key}.max_element_length_m"),
            "m",
            &format!("Largest element length of the {name} shaft's mesh rule: nodes at its ends, section changes, gears, bearings and couplings, each interval in equal elements no longer than this"),
        )?
        .min(0.0),
    );
    Ok(())
}

/// The parameters of one gear of a system file; `body` its mass and inertias as built (the
/// start values of those the file leaves out), `what` as the text names it.
pub(super) fn gear(r: &mut Rows, g: &GearItem, body: &GearBody, what: &str) -> Result<()> {
    let (n, key) = (format!("gear.{}", g.name), format!("gears.{}", g.name));
    let k = |f: &str| format!("{key}.{f}");
    let v = |f: &str| format!("{n}.{f}");
    r.push(
        r.count(
            &v("teeth"),
            &k("teeth"),
            &format!("Number of teeth of the {what}"),
        )?
        .min(1.0),
    );
    r.push(
        r.real(
            &v("module"),
            &k("module_m"),
            "m",
            &format!("Module of the {what}"),
        )?
        .min(0.0),
    );
    r.push(
        r.real(
            &v("pressureAngle"),
            &k("pressure_angle_deg"),
            "deg",
            &format!("Pressure angle of the {what}"),
        )?
        .min(0.0)
        .max(45.0),
    );
    r.push(
        r.real(
            &v("faceWidth"),
            &k("face_width_m"),
            "m",
            &format!("Face width of the {what}"),
        )?
        .min(0.0),
    );
    r.push(r.ratio_or(
        &v("profileShift"),
        &k("profile_shift"),
        0.0,
        &format!("Profile shift coefficient x of the {what}"),
    )?);
    for (fmu, field, text) in [
        (
            "addendumCoefficient",
            "addendum_coefficient",
            "Addendum coefficient h_a*",
        ),
        (
            "dedendumCoefficient",
            "dedendum_coefficient",
            "Dedendum coefficient h_f*",
        ),
        (
            "rootFilletCoefficient",
            "root_fillet_coefficient",
            "Root fillet radius coefficient rho_f* of the basic rack",
        ),
    ] {
        r.push(
            r.ratio(&v(fmu), &k(field), &format!("{text} of the {what}"))?
                .min(0.0),
        );
    }
    r.push(
        r.real(
            &v("youngsModulus"),
            &k("youngs_modulus_pa"),
            "Pa",
            &format!("Young's modulus of the {what} (potential-energy mesh stiffness)"),
        )?
        .min(0.0),
    );
    r.push(
        r.ratio(
            &v("poissonRatio"),
            &k("poisson_ratio"),
            &format!("Poisson's ratio of the {what} (potential-energy mesh stiffness)"),
        )?
        .min(0.0)
        .max(0.5),
    );
    r.push(
        r.real(
            &v("density"),
            &k("density_kg_m3"),
            "kg/m3",
            &format!("Density of the {what}'s body (its mass and inertias when not given)"),
        )?
        .min(0.0),
    );
    let disc =
        "when not set: those of a disc of the pitch diameter and the face width minus the bore";
    for (fmu, field, unit, value, text) in [
        ("mass", "mass_kg", "kg", body.mass_kg, "Mass"),
        (
            "polarInertia",
            "polar_inertia_kg_m2",
            "kg.m2",
            body.polar_inertia_kg_m2,
            "Polar moment of inertia",
        ),
        (
            "diametralInertia",
            "diametral_inertia_kg_m2",
            "kg.m2",
            body.diametral_inertia_kg_m2,
            "Diametral moment of inertia",
        ),
    ] {
        r.push(
            r.derived(
                &v(fmu),
                &k(field),
                unit,
                value,
                &format!("{text} of the {what} ({disc})"),
            )?
            .min(0.0),
        );
    }
    r.push(
        r.real(
            &v("position"),
            &k("position_m"),
            "m",
            &format!("Axial position of the {what} from its shaft's first end"),
        )?
        .min(0.0),
    );
    Ok(())
}

/// The parameters of one bearing of a system file: position, stiffness as the file gives it
/// (one radial value, or the y, z and cross terms), dampers, the ball-pass variation when the
/// file has one.
pub(super) fn bearing(r: &mut Rows, b: &BearingItem) -> Result<()> {
    let (n, key) = (
        format!("bearing.{}", b.name),
        format!("bearings.{}", b.name),
    );
    let k = |f: &str| format!("{key}.{f}");
    let v = |f: &str| format!("{n}.{f}");
    let name = &b.name;
    r.push(
        r.real(
            &v("position"),
            &k("position_m"),
            "m",
            &format!("Axial position of bearing {name} from its shaft's first end"),
        )?
        .min(0.0),
    );
    if b.stiffness_n_per_m.is_some() {
        r.push(
            r.real(
                &v("stiffness"),
                &k("stiffness_n_per_m"),
                "N/m",
                &format!("Radial stiffness of bearing {name}, the same in y and z"),
            )?
            .min(0.0),
        );
    } else {
        for (fmu, field, axis) in [
            ("stiffness.y", "k_yy_n_per_m", "y (v)"),
            ("stiffness.z", "k_zz_n_per_m", "z (w)"),
        ] {
            r.push(
                r.real(
                    &v(fmu),
                    &k(field),
                    "N/m",
                    &format!("Direct stiffness of bearing {name} in {axis}"),
                )?
                .min(0.0),
            );
        }
        r.push(r.real_or(
            &v("stiffness.yz"),
            &k("k_yz_n_per_m"),
            "N/m",
            0.0,
            &format!("Cross stiffness y-z of bearing {name} (k_yz^2 < k_yy k_zz)"),
        )?);
    }
    for (fmu, field, text) in [
        (
            "damping.y",
            "c_yy_n_s_per_m",
            "Damping of bearing {} in y (v)",
        ),
        (
            "damping.z",
            "c_zz_n_s_per_m",
            "Damping of bearing {} in z (w)",
        ),
        (
            "damping.yz",
            "c_yz_n_s_per_m",
            "Cross damping y-z of bearing {}",
        ),
    ] {
        r.push(r.real_or(
            &v(fmu),
            &k(field),
            "N.s/m",
            0.0,
            &format!("{}; 0 = none", text.replace("{}", name)),
        )?);
    }
    if b.ball_pass.is_some() {
        let p = |f: &str| format!("{key}.ball_pass.{f}");
        r.push(
            r.count(
                &v("balls"),
                &p("balls"),
                &format!("Number of balls of bearing {name} (ball-pass stiffness variation)"),
            )?
            .min(1.0),
        );
        r.push(
            r.real(
                &v("ballDiameter"),
                &p("ball_diameter_m"),
                "m",
                &format!("Ball diameter of bearing {name}"),
            )?
            .min(0.0),
        );
        r.push(
            r.real(
                &v("pitchDiameter"),
                &p("pitch_diameter_m"),
                "m",
                &format!("Pitch diameter of bearing {name}"),
            )?
            .min(0.0),
        );
        r.push(
            r.real(
                &v("fluctuation"),
                &p("fluctuation_n_per_m"),
                "N/m",
                &format!("Stiffness fluctuation amplitude of bearing {name} (ball passage), below its stiffness"),
            )?
            .min(0.0),
        );
        r.push(r.real(
            &v("phase"),
            &p("phase_deg"),
            "deg",
            &format!("Initial phase of the stiffness fluctuation of bearing {name}"),
        )?);
    }
    Ok(())
}

/// The parameters of one coupling of a system file: its stiffnesses, and its positions where
/// the file gives them.
pub(super) fn coupling(r: &mut Rows, c: &CouplingItem) -> Result<()> {
    let (n, key) = (
        format!("coupling.{}", c.name),
        format!("couplings.{}", c.name),
    );
    let name = &c.name;
    r.push(
        r.real(
            &format!("{n}.torsionalStiffness"),
            &format!("{key}.torsional_stiffness_n_m_per_rad"),
            "N.m/rad",
            &format!(
                "Torsional stiffness of coupling {name} between shafts {} and {}",
                c.shaft_a, c.shaft_b
            ),
        )?
        .min(0.0),
    );
    r.push(
        r.real(
            &format!("{n}.lateralStiffness"),
            &format!("{key}.lateral_stiffness_n_per_m"),
            "N/m",
            &format!("Lateral stiffness of coupling {name} in y and z"),
        )?
        .min(0.0),
    );
    for (fmu, field, shaft) in [
        ("positionA", "position_a_m", &c.shaft_a),
        ("positionB", "position_b_m", &c.shaft_b),
    ] {
        let k = format!("{key}.{field}");
        if r.has(&k) {
            r.push(
                r.real(
                    &format!("{n}.{fmu}"),
                    &k,
                    "m",
                    &format!("Axial position of coupling {name} on shaft {shaft}"),
                )?
                .min(0.0),
            );
        }
    }
    Ok(())
}
