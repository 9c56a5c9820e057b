//! Tests of the excitation models (`gearbox::excitation`); each cites the formula it checks.
//!
//! Run `cargo test --test excitation -- --nocapture report_figures` to print the figures.

use gearbox::excitation::*;
use std::f64::consts::{PI, TAU};

fn stage(n: u8) -> SpurPairGeometry {
    let p = if n == 1 {
        SpurPairParams::paper_stage1()
    } else {
        SpurPairParams::paper_stage2()
    };
    SpurPairGeometry::new(p).expect("paper geometry is valid")
}

fn pe(n: u8) -> PotentialEnergyStiffness {
    PotentialEnergyStiffness::new(&stage(n), &PotentialEnergyParams::default()).unwrap()
}

fn err_text<T: std::fmt::Debug>(r: Result<T>) -> String {
    r.expect_err("expected a validation error").to_string()
}

// ---------------------------------------------------------------- geometry

/// eps = (sqrt(ra1^2 - rb1^2) + sqrt(ra2^2 - rb2^2) - a sin(alpha_w)) / (pi m cos(alpha)),
/// MODEL.md section 1: 1.7664 and 1.7492.
#[test]
fn contact_ratios_of_both_stages() {
    assert!((stage(1).contact_ratio() - 1.7664).abs() < 1e-4);
    assert!((stage(2).contact_ratio() - 1.7492).abs() < 1e-4);
}

/// r_b = m z cos(20 deg) / 2: 25.372 / 63.429 / 20.438 / 70.477 mm (MODEL.md section 1);
/// g_alpha = eps p_b; standard centre distance a = m (z1 + z2) / 2; alpha_w = alpha.
#[test]
fn radii_path_and_centre_distance() {
    let (g1, g2) = (stage(1), stage(2));
    let mm = |x: f64| x * 1e3;
    assert!((mm(g1.base_radius(Member::Pinion)) - 25.372).abs() < 1e-3);
    assert!((mm(g1.base_radius(Member::Gear)) - 63.429).abs() < 1e-3);
    assert!((mm(g2.base_radius(Member::Pinion)) - 20.438).abs() < 1e-3);
    assert!((mm(g2.base_radius(Member::Gear)) - 70.477).abs() < 1e-3);
    assert!((mm(g1.tip_radius(Member::Pinion)) - 28.5).abs() < 1e-12);
    assert!((mm(g1.root_radius(Member::Gear)) - 65.625).abs() < 1e-12);
    assert!((mm(g1.centre_distance()) - 94.5).abs() < 1e-12);
    assert!((g1.working_pressure_angle() - 20f64.to_radians()).abs() < 1e-12);
    let pb = PI * 1.5e-3 * 20f64.to_radians().cos();
    assert!((g1.base_pitch() - pb).abs() < 1e-15);
    assert!((g1.path_of_contact() - g1.contact_ratio() * pb).abs() < 1e-15);
    // The contact radii at the ends of the path are the tip radii of the other member.
    let (r1a, r2a) = g1.contact_radii(0.0);
    let (r1e, _) = g1.contact_radii(g1.contact_ratio());
    assert!((r2a - g1.tip_radius(Member::Gear)).abs() < 1e-12);
    assert!((r1e - g1.tip_radius(Member::Pinion)).abs() < 1e-12);
    assert!(r1a > g1.tooth(Member::Pinion).form_radius);
    // The pitch point lies inside the path, within the single-contact zone here.
    let pp = g1.pitch_point_position();
    assert!(
        pp > g1.contact_ratio() - 1.0 && pp < 1.0,
        "pitch point at {pp}"
    );
}

/// z_min = 2 (h_a* - x) / sin^2(alpha) = 17.097 for x = 0 and 20 deg.
#[test]
fn undercut_limit_and_rejection() {
    let g = stage(1);
    let zmin = 2.0 / 20f64.to_radians().sin().powi(2);
    assert!((g.undercut_min_teeth(Member::Pinion) - zmin).abs() < 1e-12);
    assert!((zmin - 17.097).abs() < 1e-3);
    let msg = err_text(SpurPairGeometry::new(SpurPairParams {
        z_pinion: 14,
        ..SpurPairParams::paper_stage1()
    }));
    assert!(
        msg.starts_with("geometry.z_pinion = 14: must be >= z_min = 17.097"),
        "{msg}"
    );
    // A positive shift lowers the limit: z_min(x = 0.5) = 8.55, so 14 teeth are accepted.
    let shifted = SpurPairGeometry::new(SpurPairParams {
        z_pinion: 14,
        shift_pinion: 0.5,
        ..SpurPairParams::paper_stage1()
    })
    .unwrap();
    assert!((shifted.undercut_min_teeth(Member::Pinion) - zmin / 2.0).abs() < 1e-12);
}

/// inv(alpha_w) = inv(alpha) + 2 tan(alpha) (x1 + x2)/(z1 + z2), a = a0 cos(alpha)/cos(alpha_w);
/// giving that a explicitly reproduces alpha_w (cos(alpha_w) = a0 cos(alpha)/a).
#[test]
fn profile_shift_and_centre_distance() {
    let p = SpurPairParams {
        shift_pinion: 0.3,
        shift_gear: 0.1,
        ..SpurPairParams::paper_stage1()
    };
    let g = SpurPairGeometry::new(p.clone()).unwrap();
    let alpha = 20f64.to_radians();
    let inv = |a: f64| a.tan() - a;
    let lhs = inv(g.working_pressure_angle());
    let rhs = inv(alpha) + 2.0 * alpha.tan() * 0.4 / 126.0;
    assert!((lhs - rhs).abs() < 1e-14);
    assert!(g.centre_distance() > 94.5e-3);
    let g2 = SpurPairGeometry::new(SpurPairParams {
        centre_distance_m: Some(g.centre_distance()),
        ..p
    })
    .unwrap();
    assert!((g2.working_pressure_angle() - g.working_pressure_angle()).abs() < 1e-12);
    // x1 + x2 = 0: standard centre distance.
    let g0 = SpurPairGeometry::new(SpurPairParams {
        shift_pinion: 0.2,
        shift_gear: -0.2,
        ..SpurPairParams::paper_stage1()
    })
    .unwrap();
    assert!((g0.centre_distance() - 94.5e-3).abs() < 1e-12);
}

#[test]
fn geometry_validation_errors() {
    let base = SpurPairParams::paper_stage1;
    let msg = err_text(SpurPairGeometry::new(SpurPairParams {
        face_width_m: -3e-3,
        ..base()
    }));
    assert_eq!(
        msg,
        "geometry.face_width_m = -0.003: must be finite and > 0"
    );
    let msg = err_text(SpurPairGeometry::new(SpurPairParams {
        module_m: f64::NAN,
        ..base()
    }));
    assert!(msg.starts_with("geometry.module_m = NaN"), "{msg}");
    // Short addendum h_a* = 0.5: eps = 0.93 < 1.
    let msg = err_text(SpurPairGeometry::new(SpurPairParams {
        addendum_coeff: 0.5,
        ..base()
    }));
    assert!(msg.starts_with("geometry.contact_ratio = 0.9"), "{msg}");
    assert!(msg.contains("must be >= 1"), "{msg}");
    let msg = err_text(SpurPairGeometry::new(SpurPairParams {
        centre_distance_m: Some(80e-3),
        ..base()
    }));
    assert!(
        msg.starts_with("geometry.centre_distance_m = 0.08: must be > r_b1 + r_b2"),
        "{msg}"
    );
    let msg = err_text(SpurPairGeometry::new(SpurPairParams {
        dedendum_coeff: 0.9,
        ..base()
    }));
    assert!(
        msg.starts_with("geometry.dedendum_coeff = 0.9: must be > addendum_coeff"),
        "{msg}"
    );
}

/// s = frac(z angle / (2 pi) + phase).
#[test]
fn mesh_position_from_pinion_angle() {
    assert!((mesh_position(0.25 * TAU / 36.0, 36, 0.0) - 0.25).abs() < 1e-12);
    assert!((mesh_position(3.0 * TAU / 36.0 + 0.1 * TAU / 36.0, 36, 0.5) - 0.6).abs() < 1e-12);
    assert!((mesh_position(-0.25 * TAU / 36.0, 36, 0.0) - 0.75).abs() < 1e-12);
    let s = mesh_position(TAU / 29.0, 29, 0.0);
    assert!((0.0..1.0).contains(&s) && !(1e-12..=1.0 - 1e-12).contains(&s));
}

// ---------------------------------------------------------------- ISO 6336-1

/// q' = C1 + C2/z1 + C3/z2 (x = 0), c' = C_M C_R C_B / q', C_B = 1 + 0.5 (1.2 - 1.25) = 0.975;
/// stage 1: q' = 0.054415, c' = 14.33 N/(mm um) (tolerance +-1 % around 14.3 of the brief);
/// c_gamma = c' (0.75 eps + 0.25); c' b ~ 1.7e8 and c_gamma b ~ 2.7e8 N/m (MODEL.md section 4).
#[test]
fn iso6336_single_and_mesh_stiffness() {
    let g = stage(1);
    let iso = IsoMeshStiffness::new(&g, &IsoParams::default()).unwrap();
    let q = 0.04723 + 0.15551 / 36.0 + 0.25791 / 90.0;
    assert!((iso.q_prime - q).abs() < 1e-15);
    assert!((iso.c_b - 0.975).abs() < 1e-12);
    assert!((iso.c_prime - 0.8 * 0.975 / q).abs() < 1e-12);
    assert!(
        (iso.c_prime / 14.3 - 1.0).abs() < 0.01,
        "c' = {}",
        iso.c_prime
    );
    let cg = iso.c_prime * (0.75 * g.contact_ratio() + 0.25);
    assert!((iso.c_gamma_alpha - cg).abs() < 1e-12);
    assert!((iso.single_pair_n_per_m() - iso.c_prime * 12.0 * 1e6).abs() < 1e-3);
    assert!((iso.single_pair_n_per_m() / 1.7e8 - 1.0).abs() < 0.03);
    assert!((iso.mesh_n_per_m() / 2.7e8 - 1.0).abs() < 0.03);
    // The ISO rectangular wave keeps the ISO mean and the single value c' b.
    let rect = iso.to_rectangular().unwrap();
    assert!((rect.mean() / iso.mesh_n_per_m() - 1.0).abs() < 1e-12);
    assert!((rect.min() / iso.single_pair_n_per_m() - 1.0).abs() < 1e-12);
    assert!((iso.to_constant().unwrap().mean() - iso.mesh_n_per_m()).abs() < 1e-6);
    // Stage 2: q' with z = 29 / 100.
    let iso2 = IsoMeshStiffness::new(&stage(2), &IsoParams::default()).unwrap();
    let q2 = 0.04723 + 0.15551 / 29.0 + 0.25791 / 100.0;
    assert!((iso2.c_prime - 0.78 / q2).abs() < 1e-12);
    // Load correction (F_t/b / 100)^0.25 for specific loads below 100 N/mm.
    let low = IsoMeshStiffness::new(
        &g,
        &IsoParams {
            specific_load_n_per_mm: Some(6.25),
            ..IsoParams::default()
        },
    )
    .unwrap();
    assert!((low.c_prime / iso.c_prime - 0.5).abs() < 1e-12);
    let msg = err_text(IsoMeshStiffness::new(
        &g,
        &IsoParams {
            c_r: 1.5,
            ..IsoParams::default()
        },
    ));
    assert_eq!(msg, "iso.c_r = 1.5: must be in (0, 1]");
}

// ---------------------------------------------------------------- potential energy

/// Sainsot et al. (2004) polynomial X* = A/theta_f^2 + B h^2 + C h/theta_f + D/theta_f + E h + F
/// evaluated by hand for L* at h_fi = 2, theta_f = 0.05.
#[test]
fn sainsot_polynomial() {
    let row = potential_energy::SAINSOT_COEFFS[0];
    let (h, t) = (2.0, 0.05);
    let by_hand = -5.574e-5 / (t * t) - 1.9986e-3 * h * h - 2.3015e-4 * h / t
        + 4.7702e-3 / t
        + 0.0271 * h
        + 6.8045;
    assert!((potential_energy::sainsot_coefficient(&row, h, t) - by_hand).abs() < 1e-12);
}

/// Potential-energy k(s) for both stages: mean in 1.5e8..3.0e8 N/m, max/min in 1.5..2.2
/// (MODEL.md: literature 1.9e8-2.7e8, 1.8-2.0); share of s with two pairs = eps - 1 within
/// 1/N, both from the contact count and from the curve (k above the midpoint of min and max).
#[test]
fn potential_energy_mean_ratio_and_double_share() {
    for n in [1u8, 2] {
        let m = pe(n);
        let eps = m.contact_ratio();
        assert!(
            m.mean() > 1.5e8 && m.mean() < 3.0e8,
            "stage {n} mean {}",
            m.mean()
        );
        let ratio = m.max() / m.min();
        assert!(ratio > 1.5 && ratio < 2.2, "stage {n} max/min {ratio}");
        let samples = 1000;
        let curve = m.sample(samples);
        let two = curve
            .iter()
            .filter(|p| m.pairs_in_contact(p[0]) == 2)
            .count();
        let share = two as f64 / samples as f64;
        assert!(
            (share - (eps - 1.0)).abs() <= 1.0 / samples as f64,
            "{share}"
        );
        let mid = 0.5 * (m.max() + m.min());
        let high = curve.iter().filter(|p| p[1] > mid).count();
        let share_curve = high as f64 / samples as f64;
        assert!(
            (share_curve - (eps - 1.0)).abs() <= 1.0 / samples as f64,
            "{share_curve}"
        );
        assert!((m.double_contact_share() - (eps - 1.0)).abs() < 1e-12);
        // Mean of the samples agrees with the exact mean of the table.
        let sample_mean = curve.iter().map(|p| p[1]).sum::<f64>() / samples as f64;
        assert!((sample_mean / m.mean() - 1.0).abs() < 2e-3);
        // Periodic in s; the sum of the two pairs in the double zone.
        let s = 0.3 * (eps - 1.0);
        assert!((m.stiffness_at(s) - m.stiffness_at(s + 3.0)).abs() < 1e-6 * m.mean());
        let sum = m.pair_stiffness(s) + m.pair_stiffness(s + 1.0);
        assert!((m.stiffness_at(s) - sum).abs() < 1e-9 * m.mean());
        // Jumps at s = eps - 1 (a pair leaves) and s = 0 (a pair enters).
        let d = 1e-6;
        assert!(m.stiffness_at(eps - 1.0 - d) - m.stiffness_at(eps - 1.0 + d) > 0.3 * m.mean());
        assert!(m.stiffness_at(0.0) - m.stiffness_at(1.0 - d) > 0.3 * m.mean());
    }
}

/// Components: Hertz k_h = pi E b / (4 (1 - nu^2)); a tooth is most compliant in bending with
/// contact at its tip; the table reproduces the direct computation; the foundation term is the
/// largest single compliance (MODEL.md section 4).
#[test]
fn potential_energy_components() {
    let g = stage(1);
    let m = pe(1);
    let kh = PI * 2.1e11 * 12e-3 / (4.0 * (1.0 - 0.09));
    assert!((m.hertz_stiffness() / kh - 1.0).abs() < 1e-12);
    let eps = g.contact_ratio();
    let at_a = m.pair_compliance(0.0);
    let at_e = m.pair_compliance(eps);
    assert!(at_e.pinion.bending > 10.0 * at_a.pinion.bending);
    assert!(at_a.gear.bending > 10.0 * at_e.gear.bending);
    for u in [0.0, 0.37, 0.9, 1.4, eps] {
        let c = m.pair_compliance(u);
        assert!((m.pair_stiffness(u) / c.stiffness() - 1.0).abs() < 1e-6);
        let foundation = c.pinion.foundation + c.gear.foundation;
        let beam = c.pinion.bending + c.gear.bending + c.pinion.shear + c.gear.shear;
        assert!(foundation > 0.5 * beam, "u = {u}");
    }
    assert_eq!(m.pair_stiffness(eps + 0.01), 0.0);
    // Without the gear body the pair is stiffer.
    let no_body = PotentialEnergyStiffness::new(
        &g,
        &PotentialEnergyParams {
            include_foundation: false,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(no_body.mean() > 1.5 * m.mean());
    // Plane strain (E/(1 - nu^2)) stiffens the beam and body terms.
    let strain = PotentialEnergyStiffness::new(
        &g,
        &PotentialEnergyParams {
            plane_condition: PlaneCondition::PlaneStrain,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(strain.mean() > m.mean() && strain.mean() < m.mean() / 0.91 + 1.0);
}

#[test]
fn potential_energy_validation() {
    let g = stage(1);
    let msg = err_text(PotentialEnergyStiffness::new(
        &g,
        &PotentialEnergyParams {
            bore_radius_gear_m: 0.07,
            ..Default::default()
        },
    ));
    assert!(
        msg.starts_with("potential_energy.bore_radius_gear_m = 0.07: must be in (0, r_f"),
        "{msg}"
    );
    let msg = err_text(PotentialEnergyStiffness::new(
        &g,
        &PotentialEnergyParams {
            poisson_ratio: 0.5,
            ..Default::default()
        },
    ));
    assert_eq!(
        msg,
        "potential_energy.poisson_ratio = 0.5: must be in (-1, 0.5)"
    );
}

// ---------------------------------------------------------------- rectangular and table

/// Mean = k_s (2 - eps) + k_d (eps - 1); from (mean, ratio): k_s = mean/((2 - eps) + ratio (eps - 1)).
#[test]
fn rectangular_mean_and_double_share() {
    let eps = stage(1).contact_ratio();
    let r = RectangularStiffness::from_mean_ratio(eps, 2.2e8, 1.9).unwrap();
    assert!((r.mean() / 2.2e8 - 1.0).abs() < 1e-14);
    assert!((r.max() / r.min() - 1.9).abs() < 1e-14);
    let samples = 997;
    let curve = r.sample(samples);
    let sample_mean = curve.iter().map(|p| p[1]).sum::<f64>() / samples as f64;
    let dk = r.k_double() - r.k_single();
    assert!((sample_mean - r.mean()).abs() <= dk / samples as f64 + 1e-6);
    let two = curve.iter().filter(|p| p[1] == r.k_double()).count();
    assert!((two as f64 / samples as f64 - (eps - 1.0)).abs() <= 1.0 / samples as f64);
    // Double contact on [0, eps - 1).
    assert_eq!(r.stiffness_at(0.0), r.k_double());
    assert_eq!(r.stiffness_at(eps - 1.0 - 1e-9), r.k_double());
    assert_eq!(r.stiffness_at(eps - 1.0), r.k_single());
    assert_eq!(r.stiffness_at(-0.01), r.k_single());
    assert_eq!(r.pairs_in_contact(0.1), 2);
    let v = RectangularStiffness::from_values(1.5, 1e8, 2e8).unwrap();
    assert!((v.mean() - 1.5e8).abs() < 1e-6);
}

#[test]
fn rectangular_and_constant_validation() {
    let msg = err_text(RectangularStiffness::from_mean_ratio(0.9, 2e8, 1.8));
    assert_eq!(msg, "contact_ratio = 0.9: must be >= 1");
    let e = RectangularStiffness::from_values(0.9, 1e8, 2e8).unwrap_err();
    assert_eq!(
        e.in_context("mesh.stage1").to_string(),
        "mesh.stage1.contact_ratio = 0.9: must be >= 1"
    );
    let msg = err_text(RectangularStiffness::from_values(1.6, 2e8, 1e8));
    assert!(
        msg.starts_with("k_double_n_per_m = 100000000: must be >= k_single"),
        "{msg}"
    );
    let msg = err_text(RectangularStiffness::from_mean_ratio(1.6, 2e8, 0.5));
    assert_eq!(msg, "max_over_min = 0.5: must be finite and >= 1");
    let msg = err_text(ConstantStiffness::new(0.0));
    assert_eq!(msg, "k_n_per_m = 0: must be finite and > 0");
    assert_eq!(ConstantStiffness::new(2e8).unwrap().stiffness_at(0.7), 2e8);
}

/// A table with the wave's jump points reproduces the rectangular model exactly; a table of N
/// uniform samples reproduces it away from the jumps, and its mean to within (k_d - k_s)/N.
#[test]
fn table_reproduces_rectangular() {
    let eps = stage(2).contact_ratio();
    let r = RectangularStiffness::from_mean_ratio(eps, 2.2e8, 1.9).unwrap();
    let exact = TableStiffness::from_points(&r.table_points()).unwrap();
    for i in 0..1000 {
        let s = -1.0 + 3.0 * i as f64 / 1000.0;
        assert!(
            (exact.stiffness_at(s) - r.stiffness_at(s)).abs() < 1e-6,
            "s = {s}"
        );
    }
    assert!((exact.mean() / r.mean() - 1.0).abs() < 1e-12);
    assert_eq!(exact.max(), r.max());
    assert_eq!(exact.min(), r.min());

    let n = 400;
    let pts: Vec<(f64, f64)> = r.sample(n).iter().map(|p| (p[0], p[1])).collect();
    let sampled = TableStiffness::from_points(&pts).unwrap();
    let dk = r.k_double() - r.k_single();
    assert!((sampled.mean() - r.mean()).abs() <= dk / n as f64);
    for i in 0..2000 {
        let s = i as f64 / 2000.0;
        let near_jump = s.min(1.0 - s) < 1.0 / n as f64 || (s - (eps - 1.0)).abs() < 1.0 / n as f64;
        if !near_jump {
            assert!(
                (sampled.stiffness_at(s) - r.stiffness_at(s)).abs() < 1e-6,
                "s = {s}"
            );
        }
    }
    // Via CSV text, too.
    let mut csv = String::from("s,k_n_per_m\n");
    for (s, k) in r.table_points() {
        csv.push_str(&format!("{s:.17},{k:.17e}\n"));
    }
    let t = TableStiffness::from_csv_str(&csv, "rect.csv", None).unwrap();
    assert!((t.stiffness_at(0.5) - r.stiffness_at(0.5)).abs() < 1e-6);
    assert!((t.mean() / r.mean() - 1.0).abs() < 1e-12);
}

/// Periodic linear interpolation, including the segment across s = 1; pinion-angle tables
/// convert with s = z angle / (2 pi).
#[test]
fn table_interpolation_and_angle_header() {
    let t = TableStiffness::from_points(&[(0.25, 1e8), (0.75, 2e8)]).unwrap();
    assert!((t.stiffness_at(0.5) - 1.5e8).abs() < 1e-6);
    assert!((t.stiffness_at(0.0) - 1.5e8).abs() < 1e-6); // across the boundary
    assert!((t.stiffness_at(1.0) - 1.5e8).abs() < 1e-6);
    assert!((t.stiffness_at(0.875) - 1.75e8).abs() < 1e-6);
    assert!((t.mean() - 1.5e8).abs() < 1e-6);
    let z = 36u32;
    let p = TAU / z as f64;
    let csv = format!(
        "# exported from a contact analysis\npinion_angle_rad, k_n_per_m\n0, 1e8\n{}, 3e8\n\n{}, 1e8\n",
        0.5 * p,
        p
    );
    let t = TableStiffness::from_csv_str(&csv, "angle.csv", Some(z)).unwrap();
    assert!((t.stiffness_at(0.25) - 2e8).abs() < 1e-6);
    assert!((t.mean() - 2e8).abs() < 1e-6);
    let s = mesh_position(0.25 * p, z, 0.0);
    assert!((t.stiffness_at(s) - 2e8).abs() < 1e-3);
}

#[test]
fn table_csv_errors_name_lines() {
    let cases: [(&str, &str); 8] = [
        (
            "s,k_n_per_m\n0,1e8\n0.5,abc\n",
            "t.csv, line 3: column 2 'abc' is not a number",
        ),
        (
            "s,k_n_per_m\n0,1e8\n0.6,2e8\n0.5,2e8\n",
            "t.csv, line 4: s = 0.5: must be >= the previous s = 0.6 (sorted)",
        ),
        (
            "x,k_n_per_m\n0,1e8\n",
            "t.csv, line 1: header column 1 is 'x': must be 's' or 'pinion_angle_rad'",
        ),
        (
            "s,k\n0,1e8\n",
            "t.csv, line 1: header column 2 is 'k': must be 'k_n_per_m'",
        ),
        (
            "s,k_n_per_m\n\n0,1e8\n0.5,2e8,3\n",
            "t.csv, line 4: expected 2 comma-separated columns, found 3",
        ),
        (
            "s,k_n_per_m\n0,1e8\n0.5,-2e8\n",
            "t.csv, line 3: k = -200000000: must be finite and > 0 N/m",
        ),
        (
            "s,k_n_per_m\n0,1e8\n1.5,2e8\n",
            "t.csv, line 3: s = 1.5: must be in [0, 1]",
        ),
        (
            "pinion_angle_rad,k_n_per_m\n0,1e8\n",
            "t.csv, line 1: a 'pinion_angle_rad' table needs the pinion tooth number",
        ),
    ];
    for (text, want) in cases {
        let got = err_text(TableStiffness::from_csv_str(text, "t.csv", None));
        assert_eq!(got, want);
    }
    // An angle beyond one mesh period (2 pi / z): named line, and the rule of conversion.
    let got = err_text(TableStiffness::from_csv_str(
        "pinion_angle_rad,k_n_per_m\n0,1e8\n0.2,2e8\n",
        "a.csv",
        Some(36),
    ));
    assert!(got.starts_with("a.csv, line 3: s = 1.14"), "{got}");
    assert!(got.contains("2 pi / z_pinion"), "{got}");
    let got = err_text(TableStiffness::from_csv_file(
        std::path::Path::new("/nonexistent/k.csv"),
        None,
    ));
    assert!(got.starts_with("/nonexistent/k.csv: "), "{got}");
}

// ---------------------------------------------------------------- damping, TE

/// c = 2 zeta sqrt(k m_e), m_e = 1/(r_p^2/J_p + r_g^2/J_g).
#[test]
fn mesh_damping_closed_form() {
    let (rp, jp, rg, jg) = (25.372e-3, 2e-4, 63.429e-3, 3.04e-3);
    let me = 1.0 / (rp * rp / jp + rg * rg / jg);
    let c = mesh_damping(0.05, 2e8, rp, jp, rg, jg).unwrap();
    assert!((c - 0.1 * (2e8 * me).sqrt()).abs() < 1e-9);
    let msg = err_text(mesh_damping(-0.1, 2e8, rp, jp, rg, jg));
    assert_eq!(msg, "damping_ratio = -0.1: must be finite and >= 0");
}

/// e(s) = sum_k A_k sin(2 pi k s + phi_k); de/ds checked against a central difference.
#[test]
fn transmission_error_harmonics() {
    let te = TransmissionError::new(&[2e-6, 0.5e-6], &[0.0, PI / 2.0]).unwrap();
    assert!((te.value_at(0.25) - (2e-6 + 0.5e-6 * (PI + PI / 2.0).sin())).abs() < 1e-18);
    assert!((te.value_at(0.0) - 0.5e-6).abs() < 1e-18);
    assert!((te.value_at(0.3) - te.value_at(1.3)).abs() < 1e-17);
    let h = 1e-6;
    let fd = (te.value_at(0.37 + h) - te.value_at(0.37 - h)) / (2.0 * h);
    assert!((te.slope_at(0.37) - fd).abs() < 1e-9 * te.amplitude_bound() * TAU * 2.0 + 1e-15);
    assert_eq!(TransmissionError::zero().value_at(0.4), 0.0);
    let msg = err_text(TransmissionError::new(&[1e-6, -1e-6], &[0.0, 0.0]));
    assert_eq!(
        msg,
        "transmission_error.amplitudes_m[1] = -0.000001: must be finite and >= 0"
    );
    let msg = err_text(TransmissionError::new(&[1e-6], &[0.0, 0.0]));
    assert!(
        msg.starts_with("transmission_error.phases_rad.len = 2"),
        "{msg}"
    );
    let msg = err_text(TransmissionError::new(&[1e-6], &[f64::INFINITY]));
    assert_eq!(
        msg,
        "transmission_error.phases_rad[0] = inf: must be finite"
    );
}

// ---------------------------------------------------------------- bearing

/// f_b / f_shaft = (Z/2)(1 - (d/D) cos(contact angle)) = 4 (1 - 8.7/37.65) = 3.0757 (Table 3).
#[test]
fn ball_pass_factor_table3() {
    let f = BallBearingGeometry::default()
        .outer_race_ball_pass_factor()
        .unwrap();
    assert!((f - 3.0757).abs() < 1e-4, "{f}");
    let fi = BallBearingGeometry::default()
        .inner_race_ball_pass_factor()
        .unwrap();
    assert!((f + fi - 8.0).abs() < 1e-12); // outer + inner = Z
    let msg = err_text(
        BallBearingGeometry {
            pitch_diameter_m: 5e-3,
            ..Default::default()
        }
        .outer_race_ball_pass_factor(),
    );
    assert!(
        msg.starts_with("bearing.pitch_diameter_m = 0.005: must be > ball_diameter_m"),
        "{msg}"
    );
}

/// k_b(phi) = k_bs + k_a sin(f phi + beta), k_bs = (8.95e8 + 8.21e8)/2 = 8.58e8,
/// k_a = (8.95e8 - 8.21e8)/2 = 3.7e7 N/m.
#[test]
fn bearing_stiffness_at_angles() {
    let b = BearingStiffness::paper(0.0).unwrap();
    assert!((b.mean() - 8.58e8).abs() < 1.0);
    assert!((b.amplitude() - 3.7e7).abs() < 1.0);
    let f = b.ball_pass_factor();
    assert!((b.stiffness_at(0.0) - 8.58e8).abs() < 1.0);
    assert!((b.stiffness_at(PI / (2.0 * f)) - 8.95e8).abs() < 1.0);
    assert!((b.stiffness_at(3.0 * PI / (2.0 * f)) - 8.21e8).abs() < 1.0);
    // One shaft revolution advances the phase by 2 pi f.
    let phi = 0.3;
    let want = 8.58e8 + 3.7e7 * (f * (phi + TAU)).sin();
    assert!((b.stiffness_at(phi + TAU) - want).abs() < 1.0);
    // f_b = factor f_shaft: 25.63 Hz on the input shaft at 500 rpm (MODEL.md section 1).
    assert!((b.ball_pass_frequency(500.0 / 60.0) - 25.63).abs() < 0.01);
    let shifted = BearingStiffness::paper(PI / 2.0).unwrap();
    assert!((shifted.stiffness_at(0.0) - 8.95e8).abs() < 1.0);
    let h = 1e-7;
    let fd = (b.stiffness_at(phi + h) - b.stiffness_at(phi - h)) / (2.0 * h);
    assert!((b.slope_at(phi) - fd).abs() < 1e-5 * b.amplitude() * f);
}

#[test]
fn bearing_validation() {
    let msg = err_text(BearingStiffness::new(8e8, 9e8, 3.0, 0.0));
    assert!(
        msg.starts_with("bearing.k_a_n_per_m = 900000000: must be in [0, k_bs = 800000000)"),
        "{msg}"
    );
    let msg = err_text(BearingStiffness::from_even_odd(8e8, 9e8, 3.0, 0.0));
    assert!(
        msg.starts_with("bearing.k_even_n_per_m = 800000000: must be >= k_odd"),
        "{msg}"
    );
    let msg = err_text(BearingStiffness::new(8e8, 1e7, 0.0, 0.0));
    assert_eq!(msg, "bearing.ball_pass_factor = 0: must be finite and > 0");
}

// ---------------------------------------------------------------- enum and report

#[test]
fn enum_dispatch_matches_models() {
    let r = RectangularStiffness::from_mean_ratio(1.7, 2e8, 1.8).unwrap();
    let models = [
        MeshStiffness::Constant(ConstantStiffness::new(2e8).unwrap()),
        MeshStiffness::Rectangular(r),
        MeshStiffness::PotentialEnergy(Box::new(pe(1))),
        MeshStiffness::Table(TableStiffness::from_points(&r.table_points()).unwrap()),
    ];
    for m in &models {
        assert!(m.min() <= m.mean() && m.mean() <= m.max());
        for p in m.sample(50) {
            assert!(p[1] >= m.min() - 1.0 && p[1] <= m.max() + 1.0);
        }
    }
    assert_eq!(models[1].stiffness_at(0.1), r.stiffness_at(0.1));
}

/// Prints the computed figures (for the validation table); asserts nothing beyond validity.
#[test]
fn report_figures() {
    for n in [1u8, 2] {
        let g = stage(n);
        let iso = IsoMeshStiffness::new(&g, &IsoParams::default()).unwrap();
        let m = pe(n);
        let two = m
            .sample(10_000)
            .iter()
            .filter(|p| m.pairs_in_contact(p[0]) == 2)
            .count();
        println!(
            "stage {n}: eps = {:.5}; ISO c' = {:.3}, c_gamma = {:.3} N/(mm um) ({:.4e} / {:.4e} N/m); \
             PE mean {:.4e}, min {:.4e}, max {:.4e} N/m, max/min {:.3}, double share {:.4} (eps - 1 = {:.4})",
            g.contact_ratio(),
            iso.c_prime,
            iso.c_gamma_alpha,
            iso.single_pair_n_per_m(),
            iso.mesh_n_per_m(),
            m.mean(),
            m.min(),
            m.max(),
            m.max() / m.min(),
            two as f64 / 10_000.0,
            g.contact_ratio() - 1.0
        );
    }
}
