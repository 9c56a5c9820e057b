//! System files: the paper's gearbox as one (`systems/paper_items.toml`), the examples under
//! `systems/` against closed forms, and the rules of a train with one failing file each.

use gearbox::config::Config;
use gearbox::excitation::MeshStiffnessModel;
use gearbox::gearbox::Gearbox;
use std::path::Path;

/// The configuration of a system file (its own keys `name` and `description` set aside).
fn load(name: &str) -> Config {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("systems")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
    system_file(&text, name).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn system_file(text: &str, origin: &str) -> gearbox::error::Result<Config> {
    gearbox::fmu::system::parse(text, origin).map(|f| f.config)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// `systems/paper_items.toml` is the paper's gearbox: the same System and Train as the paper
/// layout's defaults, statics and modes equal to 1e-12 relative.
#[test]
fn paper_file_is_the_paper_gearbox() {
    let cfg = load("paper_items.toml");
    assert!(cfg.has_items());
    let file = Gearbox::new(&cfg).unwrap();
    let paper = Gearbox::paper();
    // the same System: the file's line-of-action rule gives the paper's directions to 1e-15 rad
    let mut sys = file.system.clone();
    for (m, p) in sys.meshes.iter_mut().zip(&paper.system.meshes) {
        assert!((m.direction_rad - p.direction_rad).abs() < 1e-15);
        m.direction_rad = p.direction_rad;
    }
    assert_eq!(sys, paper.system, "the same System");
    let (a, b) = (&file.train, &paper.train);
    assert_eq!(a.shafts, b.shafts);
    for (x, y) in a.bearings.iter().zip(&b.bearings) {
        assert_eq!((&x.name, x.stiffness), (&y.name, y.stiffness));
    }
    assert_eq!(a.bearings.len(), b.bearings.len());
    assert_eq!((a.input_end, a.output_end), (b.input_end, b.output_end));
    assert_eq!(a.overall_ratio, b.overall_ratio);
    assert_eq!(a.meshes.len(), b.meshes.len());
    for (m, n) in a.meshes.iter().zip(&b.meshes) {
        assert_eq!(
            (&m.name, m.pinion, m.gear, m.teeth, m.cycles_per_input_rev),
            (&n.name, n.pinion, n.gear, n.teeth, n.cycles_per_input_rev)
        );
        assert_eq!(m.settings, n.settings);
        assert_eq!(m.pressure_angle_rad, n.pressure_angle_rad);
        assert_eq!(m.stiffness.mean(), n.stiffness.mean());
    }
    let (sa, sb) = (file.statics().unwrap(), paper.statics().unwrap());
    for (x, y) in sa.q_full.iter().zip(&sb.q_full) {
        assert!((x - y).abs() <= 1e-12 * sb.q_full.iter().fold(0.0f64, |m, v| m.max(v.abs())));
    }
    for (x, y) in sa.mesh_forces_n.iter().zip(&sb.mesh_forces_n) {
        assert!(rel(*x, *y) <= 1e-12, "{x} {y}");
    }
    let (ma, mb) = (file.modes().unwrap(), paper.modes().unwrap());
    assert_eq!(ma.modes.len(), mb.modes.len());
    for (x, y) in ma.modes.iter().zip(&mb.modes) {
        assert!(rel(x.frequency_hz, y.frequency_hz) <= 1e-12);
        assert_eq!(x.kind, y.kind);
    }
}

/// The line-of-action rule a = 180 deg - psi_c + s alpha_w turns the paper file's shaft
/// positions (intermediate shaft at 180 deg from the input shaft, output shaft at
/// 270 - beta - 2 alpha from the intermediate one) into the paper's stage directions alpha and
/// beta - 90 deg + alpha, at every phase angle beta; and the tooth force pushes each driven
/// gear away from its pinion (the loaded tangent, not the other one).
#[test]
fn line_of_action_rule_gives_the_paper_stage_angles() {
    for beta in [54.0, 120.0, 180.0, 250.0, 306.0] {
        let mut paper = Config::default();
        paper.mesh.phase_angle_deg = beta;
        let mut file = load("paper_items.toml");
        file.shafts[2].angle_deg = Some(270.0 - beta - 40.0);
        let sys = file.build_system_with_mesh_means(&[2.4e8, 2.4e8]).unwrap();
        for (i, m) in sys.meshes.iter().enumerate() {
            let want = paper.mesh_direction_rad(i);
            let d = (m.direction_rad - want).rem_euclid(std::f64::consts::TAU);
            assert!(
                d.min(std::f64::consts::TAU - d) < 1e-12,
                "beta {beta} stage {i}"
            );
        }
    }
    let g = Gearbox::new(&load("paper_items.toml")).unwrap();
    let built = g.config.items().build(&g.config, None).unwrap();
    let r = g.statics().unwrap();
    for (k, m) in g.system.meshes.iter().enumerate() {
        // force of the pinion on the driven gear: sigma F u_gear = -F sigma (sin a, cos a)
        let md = &g.assembly.meshes[k];
        let f = r.mesh_forces_n[k];
        let on_gear = [-md.sigma * f * md.u[3], -md.sigma * f * md.u[4]];
        let (sp, sq) = (
            g.system.gears[m.pinion].at.shaft,
            g.system.gears[m.gear].at.shaft,
        );
        let (a, b) = (built.positions_m[sp], built.positions_m[sq]);
        let c = [b[0] - a[0], b[1] - a[1]];
        let cn = c[0].hypot(c[1]);
        let radial = (on_gear[0] * c[0] + on_gear[1] * c[1]) / cn;
        let alpha_w = built.geometry[k].working_pressure_angle();
        assert!(
            rel(radial, f * alpha_w.sin()) < 1e-9,
            "mesh {k}: separating force {radial}"
        );
    }
}

fn gearbox_of(name: &str, sets: &[&str]) -> Gearbox {
    let c = load(name).with_overrides(sets).unwrap();
    Gearbox::new(&c).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Force vector of mesh `k` on its driving gear's transverse DOFs (N): -sigma F u.
fn force_on_pinion(g: &Gearbox, f: &[f64], k: usize) -> [f64; 2] {
    let md = &g.assembly.meshes[k];
    [-md.sigma * f[k] * md.u[0], -md.sigma * f[k] * md.u[1]]
}

/// Single-stage reducer: the static mesh force is T / r_b; the stepped input shaft's
/// deflection at the pinion is the closed form of a beam of two sections on elastic
/// supports (unit-load integration of bending and shear, the bearings' compliance), to 1e-6.
#[test]
fn reducer_force_and_stepped_shaft_deflection() {
    let g = gearbox_of("reducer.toml", &[]);
    let r = g.statics().unwrap();
    let t_in = 100.0 / g.train.overall_ratio;
    assert!((g.train.overall_ratio - 67.0 / 23.0).abs() < 1e-12);
    let rb = g.system.gears[0].base_radius_m;
    assert!((rb - 0.5 * 0.002 * 23.0 * 20f64.to_radians().cos()).abs() < 1e-15);
    let f = r.mesh_forces_n[0];
    assert!(
        rel(f, t_in / rb) < 1e-9,
        "mesh force {f} against T/r_b {}",
        t_in / rb
    );
    // closed form: supports at 0.01 and 0.092 m, load at 0.04 m, step 30 -> 25 mm at 0.08 m
    let (xa, xg, xs, xb): (f64, f64, f64, f64) = (0.01, 0.04, 0.08, 0.092);
    let (e, gm, kappa, k) = (2.08e11, 8e10, 10.0 / 9.0, 5e8);
    let pi = std::f64::consts::PI;
    let (d1, d2) = (0.030f64, 0.025f64);
    let (i1, i2) = (pi * d1.powi(4) / 64.0, pi * d2.powi(4) / 64.0);
    let (a1, a2) = (pi * d1 * d1 / 4.0, pi * d2 * d2 / 4.0);
    let l = xb - xa;
    let (ra, rb_) = ((xb - xg) / l, (xg - xa) / l);
    let bend = ra * ra * (xg - xa).powi(3) / (3.0 * e * i1)
        + rb_ * rb_ * ((xb - xg).powi(3) - (xb - xs).powi(3)) / (3.0 * e * i1)
        + rb_ * rb_ * (xb - xs).powi(3) / (3.0 * e * i2);
    let shear = ra * ra * (xg - xa) * kappa / (gm * a1)
        + rb_ * rb_ * ((xs - xg) * kappa / (gm * a1) + (xb - xs) * kappa / (gm * a2));
    let bearings = (ra * ra + rb_ * rb_) / k;
    let unit = bend + shear + bearings;
    let fv = force_on_pinion(&g, &r.mesh_forces_n, 0);
    let node = g.system.global_node(g.system.gears[0].at);
    let d = &g.assembly.dofs;
    use gearbox::model::DofKind;
    let q = [
        r.q_full[d.full(node, DofKind::V).unwrap()],
        r.q_full[d.full(node, DofKind::W).unwrap()],
    ];
    let want = [fv[0] * unit, fv[1] * unit];
    let err = (q[0] - want[0]).hypot(q[1] - want[1]) / want[0].hypot(want[1]);
    assert!(
        err < 1e-6,
        "deflection {q:?} against the closed form {want:?} ({err:e})"
    );
    // the shoulder is a node and the bearing sits 12 mm from it
    let x = |at| g.system.axial_position_m(at);
    assert!((x(g.system.bearings[1].at) - 0.092).abs() < 1e-12);
    assert!(g.system.shafts[0]
        .sections
        .iter()
        .any(|s| s.radius_m == 0.0125));
}

/// The reducer with rigid shafts and bearings and free torsion: its torsional mode is the
/// two-inertia closed form omega^2 = k (r_1^2 / J_1 + r_2^2 / J_2), J the gear's disc and
/// its shaft's polar inertia.
#[test]
fn reducer_rigid_torsional_mode_is_the_two_inertia_form() {
    let mut sets = vec![
        "shaft.rigid=true".to_string(),
        "shaft.rigid_factor=1e4".to_string(),
        "boundary.torsion=\"free\"".to_string(),
        "meshes.stage.model=\"constant\"".to_string(),
    ];
    for b in ["input_a", "input_b", "output_a", "output_b"] {
        sets.push(format!("bearings.{b}.stiffness_n_per_m=1e13"));
    }
    let g = gearbox_of(
        "reducer.toml",
        &sets.iter().map(String::as_str).collect::<Vec<_>>(),
    );
    let modes = g.modes().unwrap();
    let pi = std::f64::consts::PI;
    let shaft_j = |sh: &gearbox::model::ShaftSpec| -> f64 {
        sh.sections
            .iter()
            .zip(&sh.element_lengths_m)
            .map(|(s, l)| s.density_kg_m3 * s.polar_moment() * l)
            .sum()
    };
    let gear = |i: usize| {
        let gs = &g.system.gears[i];
        (
            gs.base_radius_m,
            gs.body.polar_inertia_kg_m2 + shaft_j(&g.system.shafts[gs.at.shaft]),
        )
    };
    let ((r1, j1), (r2, j2)) = (gear(0), gear(1));
    // the disc of the pitch diameter and face width minus the bore (the shaft's 30 mm)
    let (rp, ri, b) = (0.023, 0.015, 0.02);
    let m = 7850.0 * pi * (rp * rp - ri * ri) * b;
    assert!(
        rel(
            g.system.gears[0].body.polar_inertia_kg_m2,
            m * (rp * rp + ri * ri) / 2.0
        ) < 1e-12
    );
    let k = g.system.meshes[0].stiffness_n_per_m;
    let f = (k * (r1 * r1 / j1 + r2 * r2 / j2)).sqrt() / (2.0 * pi);
    let torsional: Vec<f64> = modes
        .modes
        .iter()
        .filter(|m| m.kind == gearbox::solve::modal::ModeKind::Torsional)
        .map(|m| m.frequency_hz)
        .collect();
    assert!(
        rel(torsional[0], f) < 2e-3,
        "first torsional mode {} Hz against {f} Hz",
        torsional[0]
    );
}

/// Three-stage reducer: overall ratio 30 from the teeth, each mesh force the torque on its
/// pinion's shaft over the pinion's base radius.
#[test]
fn three_stage_ratio_and_mesh_forces() {
    let g = gearbox_of("three_stage.toml", &[]);
    assert!(
        rel(
            g.train.overall_ratio,
            50.0 / 20.0 * 54.0 / 18.0 * 72.0 / 18.0
        ) < 1e-12
    );
    let r = g.statics().unwrap();
    let mut torque = 100.0 / g.train.overall_ratio;
    for (k, m) in g.system.meshes.iter().enumerate() {
        let rb = g.system.gears[m.pinion].base_radius_m;
        assert!(rel(r.mesh_forces_n[k], torque / rb) < 1e-9, "mesh {k}");
        torque *= g.system.gears[m.gear].base_radius_m / rb;
    }
    assert!(rel(torque, 100.0) < 1e-12);
    let s: Vec<f64> = g.train.shafts.iter().map(|s| s.sense).collect();
    assert_eq!(s, vec![1.0, -1.0, 1.0, -1.0]);
}

/// Idler train: the idler's bearings carry the vector sum of its two mesh forces, each
/// force's direction taken from the shaft positions alone (F (sin alpha_w c + cos alpha_w t)
/// on the driven gear, c the unit line of centres from its pinion, t = s_p c rotated by
/// +90 deg).
#[test]
fn idler_bearings_carry_the_vector_sum_of_its_mesh_forces() {
    let g = gearbox_of("idler.toml", &[]);
    let built = g.config.items().build(&g.config, None).unwrap();
    let r = g.statics().unwrap();
    let on_driven = |k: usize| {
        let m = &g.system.meshes[k];
        let (sp, sq) = (
            g.system.gears[m.pinion].at.shaft,
            g.system.gears[m.gear].at.shaft,
        );
        let (a, b) = (built.positions_m[sp], built.positions_m[sq]);
        let d = (b[0] - a[0]).hypot(b[1] - a[1]);
        let c = [(b[0] - a[0]) / d, (b[1] - a[1]) / d];
        let s = g.train.shafts[sp].sense;
        let t = [-s * c[1], s * c[0]];
        let aw = built.geometry[k].working_pressure_angle();
        let f = r.mesh_forces_n[k];
        [
            f * (aw.sin() * c[0] + aw.cos() * t[0]),
            f * (aw.sin() * c[1] + aw.cos() * t[1]),
        ]
    };
    // on the idler: mesh "in" drives it, it drives mesh "out" (the reaction of the latter)
    let (fi, fo) = (on_driven(0), on_driven(1));
    let mesh_sum = [fi[0] - fo[0], fi[1] - fo[1]];
    let idler = 1;
    let mut bearing_sum = [0.0; 2];
    for (b, rb) in g.system.bearings.iter().zip(&r.bearings) {
        if b.at.shaft == idler {
            bearing_sum[0] += rb.force_n[0];
            bearing_sum[1] += rb.force_n[1];
        }
    }
    let scale = r.mesh_forces_n[0];
    assert!((bearing_sum[0] + mesh_sum[0]).hypot(bearing_sum[1] + mesh_sum[1]) < 1e-9 * scale);
    // and the model's own force on the output gear has the same direction
    let md = &g.assembly.meshes[1];
    let model = [
        -md.sigma * r.mesh_forces_n[1] * md.u[3],
        -md.sigma * r.mesh_forces_n[1] * md.u[4],
    ];
    assert!((model[0] - fo[0]).hypot(model[1] - fo[1]) < 1e-9 * scale);
    // an idler changes no ratio: both meshes carry T_in / r_b1
    let t_in = 100.0 / g.train.overall_ratio;
    assert!(rel(r.mesh_forces_n[1], t_in / g.system.gears[0].base_radius_m) < 1e-9);
    assert!(rel(g.train.overall_ratio, 40.0 / 25.0) < 1e-12);
}

fn involute(a: f64) -> f64 {
    a.tan() - a
}

/// Idler train: the phase of mesh "out" relative to mesh "in" is what the idler's teeth fix.
/// Hand computation for systems/idler.toml (z = 25 / 31 / 40, m = 2 mm, 20 deg, no shift):
/// the rule a = 180 - psi_c + s alpha gives a_in = 180 - 30 + 20 = 170 deg (the driver turns
/// +1) and a_out = 180 + 40 - 20 = 200 deg (the idler drives, turning -1); the idler's tangent
/// points are at the polar angles -a_in = -170 deg (it is driven) and 180 - a_out = -20 deg (it
/// drives), in its own sense (-1) tau = 170 and 20 deg. theta_b = pi / 62 + inv 20 deg; the
/// idler's tip reaches sqrt(33^2 - (31 cos 20)^2) mm beyond A... along "in"; the driven gear's
/// start of contact on "out" is g_A = 71 sin 20 - sqrt(42^2 - (40 cos 20)^2) mm. The phase is
/// 31 (2 theta_b + 150 deg) / 2 pi - g_A,out / p_b - (L - g_A)_in / p_b = 13.5637 - 0.9390
/// - 2.6262 = 9.9986, i.e. -0.0014 cycles (0.9986). A second way: the idler's flanks pass the
/// pitch points 0.0278 idler pitches apart (trailing flank at the "in" pitch point, polar
/// angle 210 deg, with the tooth centred 2.903 deg ahead; leading flank at the "out" pitch
/// point, -40 deg, with the centre 2.903 deg behind), and the pitch points sit at
/// s = 0.8304 ("in") and 0.8568 ("out"): 0.8568 - 0.8304 - 0.0278 = -0.0014.
#[test]
fn idler_mesh_phase_is_the_hand_computed_one() {
    let g = gearbox_of("idler.toml", &[]);
    let m = 2e-3;
    let al = 20f64.to_radians();
    let pb = std::f64::consts::PI * m * al.cos();
    let theta_b = std::f64::consts::PI / 62.0 + involute(al);
    let beyond_in = ((33e-3f64).powi(2) - (31e-3 * al.cos()).powi(2)).sqrt();
    let ga_out = 71e-3 * al.sin() - ((42e-3f64).powi(2) - (40e-3 * al.cos()).powi(2)).sqrt();
    let hand = 31.0 * (2.0 * theta_b + 150f64.to_radians()) / std::f64::consts::TAU
        - ga_out / pb
        - beyond_in / pb;
    assert!((hand - 9.9986).abs() < 1e-4, "{hand}");
    let ph: Vec<f64> = g
        .train
        .meshes
        .iter()
        .map(|m| m.settings.phase_cycles)
        .collect();
    assert_eq!(ph[0], 0.0, "the first mesh keeps its configured phase");
    assert!(
        (ph[1] - hand.rem_euclid(1.0)).abs() < 1e-12,
        "{ph:?} against {hand}"
    );
    // the pitch-point route
    let pp = |k: usize| built_pitch_point(&g, k);
    let second = pp(1) - pp(0) - 0.0278;
    assert!(
        ((ph[1] - second + 0.5).rem_euclid(1.0) - 0.5).abs() < 2e-4,
        "{second}"
    );
    // a phase written for the mesh whose phase the idler fixes is refused, naming the key
    let e = load("idler.toml")
        .with_overrides(&["meshes.out.phase_cycles=0.3"])
        .and_then(|c| Gearbox::new(&c))
        .err()
        .expect("refused")
        .to_string();
    assert!(
        e.contains("meshes.out.phase_cycles") && e.contains("idler_gear"),
        "{e}"
    );
}

/// Roll position of the pitch point of mesh `k` (base pitches from A).
fn built_pitch_point(g: &Gearbox, k: usize) -> f64 {
    g.train.meshes[k].geometry.pitch_point_position()
}

/// The stiffness jumps of both idler meshes fall where the idler's own teeth enter and leave
/// contact: each flank's crossing of the start (A, the driven gear's tip circle) and end (B,
/// the driving gear's tip circle) of the active line of action, found by plane geometry from
/// the shaft positions and the involute of the idler's teeth, against the jumps of the model's
/// stiffness over the mesh positions s = z theta / (2 pi) + phase. Checked for the file and
/// with the output shaft turned to -46 deg, where the phase of mesh "out" is 0.48 cycles.
#[test]
fn idler_stiffness_jumps_follow_the_idler_teeth() {
    use std::f64::consts::{PI, TAU};
    for sets in [&[][..], &["shafts.output.angle_deg=-46"][..]] {
        let g = gearbox_of("idler.toml", sets);
        let built = g.config.items().build(&g.config, None).unwrap();
        let idler = 1; // the idler gear (index in the system's gears), on the idler shaft
        let gi = &g.system.gears[idler];
        let s_g = g.train.shafts[gi.at.shaft].sense;
        let c_g = built.positions_m[gi.at.shaft];
        let z = 31.0;
        let rb = gi.base_radius_m;
        let theta_b = PI / (2.0 * z) + involute(20f64.to_radians());
        let circ = |x: f64| (x + 0.5).rem_euclid(1.0) - 0.5;
        // events (idler pitches at c0 = 0): [entry at A, exit at B] per mesh
        let mut geo = Vec::new();
        let mut model = Vec::new();
        for k in 0..2 {
            let ms = &g.system.meshes[k];
            let (p, q) = (&g.system.gears[ms.pinion], &g.system.gears[ms.gear]);
            let (cp, cq) = (built.positions_m[p.at.shaft], built.positions_m[q.at.shaft]);
            let geom = &g.train.meshes[k].geometry;
            let a = ms.direction_rad;
            let tp = [
                cp[0] - p.base_radius_m * a.cos(),
                cp[1] + p.base_radius_m * a.sin(),
            ];
            let tq = [
                cq[0] + q.base_radius_m * a.cos(),
                cq[1] - q.base_radius_m * a.sin(),
            ];
            let len = (tq[0] - tp[0]).hypot(tq[1] - tp[1]);
            let u = [(tq[0] - tp[0]) / len, (tq[1] - tp[1]) / len];
            // the point of the line at distance l from T_p where it cuts the circle (c, r)
            let cut = |c: [f64; 2], r: f64| {
                let w = [tp[0] - c[0], tp[1] - c[1]];
                let b = w[0] * u[0] + w[1] * u[1];
                let d = (b * b - (w[0] * w[0] + w[1] * w[1] - r * r)).sqrt();
                let l = [-b - d, -b + d]
                    .into_iter()
                    .find(|l| *l >= 0.0 && *l <= len)
                    .unwrap();
                [tp[0] + l * u[0], tp[1] + l * u[1]]
            };
            use gearbox::excitation::Member;
            let pa = cut(cq, geom.tip_radius(Member::Gear));
            let pb = cut(cp, geom.tip_radius(Member::Pinion));
            let driving = ms.pinion == idler;
            let event = |pt: [f64; 2]| {
                let (dy, dz) = (pt[0] - c_g[0], pt[1] - c_g[1]);
                let r = dy.hypot(dz);
                let phi = s_g * dz.atan2(dy);
                let inv = involute((rb / r).acos());
                let theta = if driving {
                    phi - theta_b + inv
                } else {
                    phi + theta_b - inv
                };
                (theta * z / TAU).rem_euclid(1.0)
            };
            geo.push([event(pa), event(pb)]);
            let (j, n) = g.train.meshes[k].stiffness.jumps();
            assert_eq!(n, 2);
            let eps = geom.contact_ratio();
            assert!(circ(j[0]).abs() < 1e-12 && circ(j[1] - (eps - 1.0)).abs() < 1e-12);
            let ph = g.train.meshes[k].settings.phase_cycles;
            model.push([(0.0 - ph).rem_euclid(1.0), (eps - 1.0 - ph).rem_euclid(1.0)]);
        }
        let delta = geo[0][0] - model[0][0];
        for k in 0..2 {
            for e in 0..2 {
                let miss = circ(geo[k][e] - model[k][e] - delta);
                assert!(
                    miss.abs() < 1e-9,
                    "{sets:?}: mesh {k} event {e}: {miss} pitches"
                );
            }
        }
        if !sets.is_empty() {
            let d = g.train.meshes[1].settings.phase_cycles;
            assert!(circ(d).abs() > 0.4, "{d}");
        }
    }
}

/// Power split: the input torque divides between the two branches (their mesh torques add
/// up to it), neither branch idles, and a stiffer branch takes the larger share.
#[test]
fn power_split_divides_the_torque() {
    let share = |sets: &[&str]| {
        let g = gearbox_of("power_split.toml", sets);
        let r = g.statics().unwrap();
        let rb = g.system.gears[0].base_radius_m;
        let t_in = 100.0 / g.train.overall_ratio;
        let (fu, fl) = (r.mesh_forces_n[0], r.mesh_forces_n[1]);
        assert!(rel((fu + fl) * rb, t_in) < 1e-9, "branches {fu} + {fl} N");
        assert!(fu > 0.0 && fl > 0.0);
        fu / (fu + fl)
    };
    let base = share(&[]);
    assert!(base > 0.4 && base < 0.6, "upper share {base}");
    let stiffer = share(&[
        "meshes.split_upper.stiffness_n_per_m=4.8e8",
        "meshes.join_upper.stiffness_n_per_m=4.8e8",
    ]);
    assert!(
        stiffer > base + 0.02,
        "upper share {base} -> {stiffer} with stiffer upper meshes"
    );
}

/// Hollow shaft: its mass is rho pi (r^2 - r_i^2) L and its torsional stiffness
/// G pi (r^4 - r_i^4) / (2 L): the input end twists by T L / (G J).
#[test]
fn hollow_shaft_mass_and_torsion() {
    let g = gearbox_of("hollow.toml", &[]);
    let pi = std::f64::consts::PI;
    let (r, ri, l) = (0.02f64, 0.015f64, 0.3);
    let d = &g.assembly.dofs;
    use gearbox::model::DofKind;
    let v: Vec<usize> = (0..d.nodes())
        .map(|n| d.full(n, DofKind::V).unwrap())
        .collect();
    let mass: f64 = v
        .iter()
        .flat_map(|&i| v.iter().map(move |&j| (i, j)))
        .map(|(i, j)| g.assembly.m_full[(i, j)])
        .sum();
    assert!(
        rel(mass, 7850.0 * pi * (r * r - ri * ri) * l) < 1e-12,
        "mass {mass}"
    );
    let st = g.statics().unwrap();
    let theta = st.q_full[d.full(0, DofKind::Theta).unwrap()];
    let j = pi * (r.powi(4) - ri.powi(4)) / 2.0;
    assert!(rel(theta, 100.0 * l / (8e10 * j)) < 1e-12, "twist {theta}");
    // Cowper's shear coefficient of the annulus, equal to the given 10/9 when solid
    let k = g.system.shafts[0].sections[0].shear_coefficient;
    let (m, nu) = (0.75f64, 2.08e11 / (2.0 * 8e10) - 1.0);
    let c = |m: f64| {
        6.0 * (1.0 + nu) * (1.0 + m * m).powi(2)
            / ((7.0 + 6.0 * nu) * (1.0 + m * m).powi(2) + (20.0 + 12.0 * nu) * m * m)
    };
    assert!(rel(k, 10.0 / 9.0 * c(0.0) / c(m)) < 1e-12);
}

/// The error of `file` (a system file's text on top of reducer.toml's, or with --set) as
/// one line: key, value, rule.
fn error_of(sets: &[&str]) -> String {
    let c = load("reducer.toml");
    match c.with_overrides(sets).and_then(|c| Gearbox::new(&c)) {
        Ok(_) => panic!("{sets:?} was accepted"),
        Err(e) => {
            let s = e.to_string();
            assert!(!s.contains('\n'), "one line: {s}");
            s
        }
    }
}

#[test]
fn bad_gear_outside_its_shaft() {
    let e = error_of(&["gears.pinion.position_m=0.25"]);
    assert!(
        e.contains("gears.pinion.position_m = 0.25") && e.contains("outside its shaft"),
        "{e}"
    );
}

/// A zero stiffness is named by the key the file writes (a bearing's radial
/// `stiffness_n_per_m`, not the `k_yy_n_per_m` it stands for; a mesh's `stiffness_n_per_m`,
/// not the rectangular model's internal mean), so that the FMU can name its variable.
#[test]
fn bad_zero_stiffness_names_the_key_written() {
    for (set, key) in [
        (
            "bearings.input_a.stiffness_n_per_m=0",
            "bearings.input_a.stiffness_n_per_m = 0",
        ),
        (
            "meshes.stage.stiffness_n_per_m=0",
            "meshes.stage.stiffness_n_per_m = 0",
        ),
    ] {
        let e = error_of(&[set]);
        assert!(e.contains(key) && e.contains("> 0"), "{set}: {e}");
    }
}

#[test]
fn bad_bearing_outside_its_shaft() {
    let e = error_of(&["bearings.output_b.position_m=-0.01"]);
    assert!(
        e.contains("bearings.output_b.position_m = -0.01") && e.contains("outside its shaft"),
        "{e}"
    );
}

#[test]
fn bad_mesh_on_one_shaft() {
    let e = error_of(&["gears.wheel.shaft=\"input\"", "gears.wheel.position_m=0.15"]);
    assert!(
        e.contains("meshes.stage.gear") && e.contains("two shafts"),
        "{e}"
    );
}

#[test]
fn bad_gears_of_different_modules() {
    let e = error_of(&["gears.wheel.module_m=0.0025"]);
    assert!(
        e.contains("gears.wheel.module_m = 0.0025") && e.contains("cannot mesh"),
        "{e}"
    );
}

#[test]
fn bad_centre_distance_off_the_gears() {
    let e = error_of(&["shafts.output.centre_distance_m=0.0901"]);
    assert!(
        e.contains("meshes.stage")
            && e.contains("working centre distance is 0.09")
            && e.contains("tolerance 0.00001 m"),
        "{e}"
    );
    // within the tolerance it builds
    load("reducer.toml")
        .with_overrides(&["shafts.output.centre_distance_m=0.090005"])
        .and_then(|c| Gearbox::new(&c))
        .unwrap();
}

#[test]
fn bad_shaft_without_lateral_support() {
    let e = error_of(&[
        "bearings.output_b.shaft=\"input\"",
        "bearings.output_b.position_m=0.2",
    ]);
    assert!(
        e.contains("shafts.output") && e.contains("lateral support"),
        "{e}"
    );
}

#[test]
fn bad_torsional_loop_with_inconsistent_ratios() {
    let c = load("power_split.toml")
        .with_overrides(&["gears.lower_pinion.teeth=21", "gears.lower_gear.teeth=39"])
        .unwrap();
    let e = Gearbox::new(&c).unwrap_err().to_string();
    assert!(e.contains("inconsistent ratios"), "{e}");
}

#[test]
fn bad_duplicate_and_unknown_names() {
    let e = error_of(&["gears.wheel.name=\"pinion\""]);
    assert!(
        e.contains("gears.pinion.name") && e.contains("duplicate"),
        "{e}"
    );
    let e = error_of(&["bearings.input_a.shaft=\"inptu\""]);
    assert!(
        e.contains("bearings.input_a.shaft = \"inptu\"") && e.contains("no shaft of that name"),
        "{e}"
    );
    let e = load("reducer.toml")
        .with_overrides(&["meshes.nope.stiffness_n_per_m=1e8"])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("meshes.nope") && e.contains("no item of that name"),
        "{e}"
    );
}

#[test]
fn bad_sections_that_do_not_add_up() {
    let e = error_of(&["shafts.input.length_m=0.21"]);
    assert!(
        e.contains("shafts.input.length_m = 0.21") && e.contains("add up to 0.2"),
        "{e}"
    );
}

/// A file with item arrays must not also write the paper layout's sections.
#[test]
fn bad_items_beside_the_paper_layout() {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("systems/reducer.toml"))
            .unwrap();
    let e = system_file(&format!("{text}\n[gear.pinion1]\nteeth = 30\n"), "f")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("gear.pinion1.teeth = 30") && e.contains("its own train"),
        "{e}"
    );
    let e = load("reducer.toml")
        .with_overrides(&["mesh.stage1.stiffness_n_per_m=1e8"])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("mesh.stage1.stiffness_n_per_m") && e.contains("its own train"),
        "{e}"
    );
}

/// `--set` reaches item fields by name, section fields by index.
#[test]
fn set_reaches_items_by_name() {
    let c = load("reducer.toml")
        .with_overrides(&[
            "shafts.input.sections[1].outer_diameter_m=0.027",
            "meshes.stage.stiffness_n_per_m=3e8",
        ])
        .unwrap();
    assert_eq!(c.shafts[0].sections[1].outer_diameter_m, 0.027);
    assert_eq!(c.meshes[0].settings.stiffness_n_per_m, 3e8);
    let g = Gearbox::new(&c).unwrap();
    assert!(rel(g.system.meshes[0].stiffness_n_per_m, 3e8) < 1e-12);
}

fn gearbox_cli(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gearbox"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// The CLI: statics and modes of a system file by item name (tables and JSON); bad input is
/// one line with key, value and rule, exit code 2, and nothing written.
#[test]
fn cli_reports_items_by_name_and_refuses_bad_files() {
    let (code, out, err) = gearbox_cli(&["static", "--config", "systems/idler.toml", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let names: Vec<&str> = v["meshes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["in", "out"]);
    assert_eq!(v["bearings"][2]["name"], "idler_a");
    assert_eq!(v["shafts"][1]["name"], "idler");
    assert!(v["shafts"][1]["position_m"].as_f64().unwrap() > 0.0);
    let (code, out, _) = gearbox_cli(&["modes", "--config", "systems/idler.toml", "--count", "3"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("E in") && out.contains("E out") && out.contains("torsional"),
        "{out}"
    );
    let dir = std::env::temp_dir().join(format!("gearbox-systems-{}", std::process::id()));
    let shapes = dir.join("shapes.csv");
    let (code, out, err) = gearbox_cli(&[
        "modes",
        "--config",
        "systems/reducer.toml",
        "--set",
        "gears.pinion.position_m=0.3",
        "--shapes",
        shapes.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("gears.pinion.position_m = 0.3") && err.contains("outside its shaft"),
        "{err}"
    );
    assert!(!shapes.exists());
    // a coupling runs in the time simulation; a bearing damper in a modal reduction and a
    // train without a mesh are refused with the reason
    let (code, out, err) = gearbox_cli(&[
        "simulate",
        "--config",
        "systems/coupled.toml",
        "--duration",
        "0.02",
        "--discard",
        "0.01",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("stage"), "{out}");
    let (code, _, err) = gearbox_cli(&[
        "simulate",
        "--config",
        "systems/coupled.toml",
        "--set",
        "bearings.input_a.c_yy_n_s_per_m=100",
        "--set",
        "simulation.reduction=\"modal\"",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("bearings.input_a") && err.contains("does not take bearing dampers"),
        "{err}"
    );
    let (code, _, err) = gearbox_cli(&["simulate", "--config", "systems/hollow.toml"]);
    assert_eq!(code, 2);
    assert!(err.contains("at least one gear mesh"), "{err}");
}

/// The time simulation of system files: the reducer's and the three-stage reducer's mean
/// dynamic mesh forces equal their static ones (the mesh's mean stiffness and the static
/// deflection: within 0.1 %), each mesh by its name in the JSON.
#[test]
fn system_files_simulate_with_their_meshes_by_name() {
    for (file, meshes) in [
        ("systems/reducer.toml", vec!["stage"]),
        (
            "systems/three_stage.toml",
            vec!["stage1", "stage2", "stage3"],
        ),
    ] {
        let (code, out, err) = gearbox_cli(&[
            "simulate",
            "--config",
            file,
            "--duration",
            "0.25",
            "--discard",
            "0.1",
            "--json",
        ]);
        assert_eq!(code, 0, "{file}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let text = v.to_string();
        for m in &meshes {
            assert!(text.contains(&format!("\"{m}\"")), "{file}: mesh {m} named");
        }
        let (code, st, err) = gearbox_cli(&["static", "--config", file, "--json"]);
        assert_eq!(code, 0, "{err}");
        let st: serde_json::Value = serde_json::from_str(&st).unwrap();
        let statics: Vec<f64> = st["mesh_forces_n"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(statics.len(), meshes.len());
        let means = mean_mesh_forces(&v);
        assert_eq!(means.len(), meshes.len(), "{file}: {means:?}");
        for (m, s) in means.iter().zip(&statics) {
            assert!(rel(*m, *s) < 1e-3, "{file}: mean {m} N, static {s} N");
        }
    }
}

/// The mean dynamic mesh force of each mesh in a `simulate --json` document (N).
fn mean_mesh_forces(v: &serde_json::Value) -> Vec<f64> {
    v["stages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["mesh_force_n"]["mean"].as_f64().unwrap())
        .collect()
}

/// A motor shaft coupled to the reducer's input shaft: the coupling carries the input torque
/// and twists by T / k_t, the input shaft turns with the motor (ratio 1, same sense), and
/// the coupling's lateral force enters every shaft's force balance.
#[test]
fn coupling_carries_the_input_torque() {
    let g = gearbox_of("coupled.toml", &[]);
    assert_eq!(g.train.shafts[1].speed_ratio, 1.0);
    assert_eq!(g.train.shafts[1].sense, 1.0);
    let r = g.statics().unwrap();
    let c = &g.assembly.couplings[0];
    let t_in = 100.0 / g.train.overall_ratio;
    let twist = r.q_full[c.a[2]] - r.q_full[c.b[2]];
    assert!(
        rel(c.k_torsion * twist, t_in) < 1e-9,
        "coupling torque {}",
        c.k_torsion * twist
    );
    assert!(rel(twist, t_in / 2000.0) < 1e-9);
    assert!(
        r.equilibrium_residual_relative < 1e-9,
        "{}",
        r.equilibrium_residual_relative
    );
    // the mesh force is the reducer's: the coupling changes no torque
    assert!(rel(r.mesh_forces_n[0], t_in / g.system.gears[0].base_radius_m) < 1e-9);
}

/// A bearing given as k_yy, k_zz, k_yz with dampers: the matrix in K on its node's (v, w),
/// the dampers in C beside the Rayleigh part, its static reaction -K_b q.
#[test]
fn anisotropic_damped_bearing_in_k_and_c() {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("systems/reducer.toml"))
            .unwrap();
    let text = text.replacen(
        "position_m = 0.01\nstiffness_n_per_m = 5e8",
        "position_m = 0.01\nk_yy_n_per_m = 4e8\nk_zz_n_per_m = 6e8\nk_yz_n_per_m = 1e8\nc_yy_n_s_per_m = 300.0\nc_zz_n_s_per_m = 500.0\nc_yz_n_s_per_m = 100.0",
        1,
    );
    let g = Gearbox::new(&system_file(&text, "anisotropic").unwrap()).unwrap();
    let a = &g.assembly;
    let b = &a.bearings[0];
    let [v, w] = b.full;
    let k = |i, j| a.k_full[(i, j)] - a.k_shaft_full[(i, j)];
    assert_eq!([k(v, v), k(v, w), k(w, w)], [4e8, 1e8, 6e8]);
    assert_eq!(
        b.k, 5e8,
        "the mean radial stiffness the ball-pass law varies about"
    );
    let (rv, rw) = (
        a.dofs.reduced_of_full(v).unwrap(),
        a.dofs.reduced_of_full(w).unwrap(),
    );
    let (al, be) = (g.system.rayleigh_alpha_per_s, g.system.rayleigh_beta_s);
    let c = |i, j| a.c[(i, j)] - al * a.m[(i, j)] - be * a.k[(i, j)];
    assert!(
        (c(rv, rv) - 300.0).abs() < 1e-6
            && (c(rv, rw) - 100.0).abs() < 1e-6
            && (c(rw, rw) - 500.0).abs() < 1e-6
    );
    let r = g.statics().unwrap();
    let (qv, qw) = (r.q_full[v], r.q_full[w]);
    let f = r.bearings[0].force_n;
    assert!(rel(f[0], -(4e8 * qv + 1e8 * qw)) < 1e-12 && rel(f[1], -(1e8 * qv + 6e8 * qw)) < 1e-12);
    assert!(r.equilibrium_residual_relative < 1e-9);
}

// ---- the time simulation of couplings and anisotropic, damped bearings ----

use gearbox::dynamics::Simulation;

/// The reducer's text with its first bearing (`input_a`) given as `k_yy`, `k_zz`, `k_yz`
/// (N/m) and dampers `c_yy`, `c_zz`, `c_yz` (N s/m), and the extra `sets`.
fn anisotropic_reducer(k: [f64; 3], c: [f64; 3], sets: &[&str]) -> Gearbox {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("systems/reducer.toml"))
            .unwrap();
    let text = text.replacen(
        "position_m = 0.01\nstiffness_n_per_m = 5e8",
        &format!(
            "position_m = 0.01\nk_yy_n_per_m = {:e}\nk_zz_n_per_m = {:e}\nk_yz_n_per_m = {:e}\nc_yy_n_s_per_m = {:e}\nc_zz_n_s_per_m = {:e}\nc_yz_n_s_per_m = {:e}",
            k[0], k[1], k[2], c[0], c[1], c[2]
        ),
        1,
    );
    let c = system_file(&text, "anisotropic")
        .unwrap()
        .with_overrides(sets)
        .unwrap();
    Gearbox::new(&c).unwrap()
}

/// coupled.toml with its coupling moved to the input shaft's far end (`position_b_m` 0.2 m):
/// the motor's last node and the input shaft's last node are far apart in the DOF order, so
/// the coupling is a spring of the low-rank part, not of the band. `input_a`: the stiffness
/// lines of the input shaft's first bearing instead of its own.
fn coupled_far_end(sets: &[&str], input_a: Option<&str>) -> Gearbox {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("systems/coupled.toml"))
            .unwrap();
    let text = match input_a {
        Some(lines) => text.replacen(
            "position_m = 0.01\nstiffness_n_per_m = 5e8",
            &format!("position_m = 0.01\n{lines}"),
            1,
        ),
        None => text,
    };
    let text = text.replacen(
        "shaft_b = \"input\"\n",
        "shaft_b = \"input\"\nposition_b_m = 0.2\n",
        1,
    );
    let c = Config::from_toml_str(&text, "coupled at the far end")
        .unwrap()
        .with_overrides(sets)
        .unwrap();
    Gearbox::new(&c).unwrap()
}

/// Reduced DOF of a full DOF index (panics when held).
fn reduced(g: &Gearbox, full: usize) -> usize {
    g.assembly.dofs.reduced_of_full(full).unwrap()
}

/// coupled.toml in the time simulation, with the coupling in the band (the file's order)
/// and in the low-rank part (moved to the input shaft's far end): over 20 ms after 10 ms, the
/// mean coupling torque k_t (theta_a - theta_b) is the input torque, the mean twist
/// T_in / k_t and the mean mesh force T_in / r_b, within 0.5 %.
#[test]
fn coupling_carries_the_input_torque_in_the_time_simulation() {
    for g in [gearbox_of("coupled.toml", &[]), coupled_far_end(&[], None)] {
        let c = &g.assembly.couplings[0];
        let (ta, tb) = (reduced(&g, c.a[2]), reduced(&g, c.b[2]));
        let t_in = 100.0 / g.train.overall_ratio;
        let mut sim = Simulation::new(&g).unwrap();
        let dt = sim.time_step();
        let (mut twist, mut force, mut count) = (0.0, 0.0, 0.0);
        for k in 0..(0.03 / dt).round() as usize {
            sim.step().unwrap();
            if k as f64 * dt >= 0.01 {
                twist += sim.q()[ta] - sim.q()[tb];
                force += sim.outputs().mesh_force_n[0];
                count += 1.0;
            }
        }
        let (twist, force) = (twist / count, force / count);
        let static_force = t_in / g.system.gears[0].base_radius_m;
        assert!(
            rel(force, static_force) < 5e-3,
            "mean mesh force {force} N, static {static_force} N"
        );
        assert!(
            rel(c.k_torsion * twist, t_in) < 5e-3,
            "coupling torque {} N m, input torque {t_in} N m",
            c.k_torsion * twist
        );
        assert!(rel(twist, t_in / c.k_torsion) < 5e-3, "twist {twist} rad");
    }
}

/// A train whose input shaft is two shafts joined by a coupling of very large stiffness
/// (torsional 1e10 N m/rad, lateral 1e14 N/m) against the same train with the two merged
/// into one shaft (paper element: a node has v, w, theta only, so the joint is exact in the
/// limit): the mesh force history agrees within 0.5 % of its largest value.
#[test]
fn stiff_coupling_approaches_the_merged_shaft() {
    let common = r#"
[shaft]
formulation = "paper"

[boundary]
torsion = "output_held"

[load]
output_torque_n_m = 100.0
input_speed_rpm = 3000.0

[simulation]
time_step_s = 2.5e-6
"#;
    let rest = r#"
[[shafts]]
name = "output"
from = "input"
angle_deg = 90.0
sections = [{ length_m = 0.2, outer_diameter_m = 0.035 }]
max_element_length_m = 0.01

[[gears]]
name = "wheel"
shaft = "output"
position_m = 0.04
teeth = 67
module_m = 0.002
face_width_m = 0.02

[[meshes]]
name = "stage"
pinion = "pinion"
gear = "wheel"

[[bearings]]
name = "output_a"
shaft = "output"
position_m = 0.01
stiffness_n_per_m = 5e8

[[bearings]]
name = "output_b"
shaft = "output"
position_m = 0.09
stiffness_n_per_m = 5e8
"#;
    let input = |name: &str, length: f64, at: [f64; 3]| {
        format!(
            r#"
[[shafts]]
name = "{name}"
y_m = 0.0
z_m = 0.0
sections = [{{ length_m = {length}, outer_diameter_m = 0.03 }}]
max_element_length_m = 0.01

[[gears]]
name = "pinion"
shaft = "{name}"
position_m = {}
teeth = 23
module_m = 0.002
face_width_m = 0.02

[[bearings]]
name = "input_a"
shaft = "{name}"
position_m = {}
stiffness_n_per_m = 5e8

[[bearings]]
name = "input_b"
shaft = "{name}"
position_m = {}
stiffness_n_per_m = 5e8
"#,
            at[0], at[1], at[2]
        )
    };
    let extension = r#"
[[shafts]]
name = "extension"
y_m = 0.0
z_m = 0.0
sections = [{ length_m = 0.1, outer_diameter_m = 0.03 }]
max_element_length_m = 0.01

[[bearings]]
name = "extension_a"
shaft = "extension"
position_m = 0.0
stiffness_n_per_m = 5e8

[[couplings]]
name = "joint"
shaft_a = "extension"
shaft_b = "input"
torsional_stiffness_n_m_per_rad = 1e10
lateral_stiffness_n_per_m = 1e14
"#;
    let joined = format!(
        "{common}{extension}{}{rest}",
        input("input", 0.2, [0.04, 0.01, 0.09])
    );
    // the merged shaft: the extension's 0.1 m first, every position moved by it; its first
    // bearing at its first end
    let merged = format!(
        "{common}{}\n[[bearings]]\nname = \"extension_a\"\nshaft = \"input\"\nposition_m = 0.0\nstiffness_n_per_m = 5e8\n{rest}",
        input("input", 0.3, [0.14, 0.11, 0.19])
    );
    let history = |text: &str| {
        let g = Gearbox::new(&Config::from_toml_str(text, "joint").unwrap()).unwrap();
        let mut sim = Simulation::new(&g).unwrap();
        (0..8000)
            .map(|_| {
                sim.step().unwrap();
                sim.outputs().mesh_force_n[0]
            })
            .collect::<Vec<f64>>()
    };
    let (a, b) = (history(&joined), history(&merged));
    let peak = b.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let (lo, hi) = b
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
            (l.min(x), h.max(x))
        });
    assert!(
        hi - lo > 0.05 * peak,
        "the mesh force varies: {lo} .. {hi} N"
    );
    let worst = a
        .iter()
        .zip(&b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(
        worst < 5e-3 * peak,
        "largest difference {worst} N against a peak of {peak} N"
    );
}

/// An anisotropic bearing with dampers (k_yy 4e8, k_zz 6e8, k_yz 1e8 N/m): the mean bearing
/// force of a simulation (20 ms after 10 ms) is the static analysis' reaction within 0.1 %;
/// and released from its static deflection (input torque off; constant mesh stiffness, no
/// transmission error), the bearing's motion decays faster with its dampers than without.
#[test]
fn anisotropic_damped_bearing_in_the_time_simulation() {
    let k = [4e8, 6e8, 1e8];
    let g = anisotropic_reducer(k, [300.0, 500.0, 100.0], &[]);
    let reaction = g.statics().unwrap().bearings[0].force_n;
    let mut sim = Simulation::new(&g).unwrap();
    let dt = sim.time_step();
    let (mut mean, mut count) = ([0.0; 2], 0.0);
    for s in 0..(0.03 / dt).round() as usize {
        sim.step().unwrap();
        if s as f64 * dt >= 0.01 {
            let f = sim.outputs().bearing_force_n[0];
            mean[0] += f[0];
            mean[1] += f[1];
            count += 1.0;
        }
    }
    let mean = [mean[0] / count, mean[1] / count];
    let size = reaction[0].hypot(reaction[1]);
    assert!(size > 10.0, "static reaction {reaction:?} N");
    assert!(
        (mean[0] - reaction[0]).hypot(mean[1] - reaction[1]) < 1e-3 * size,
        "mean bearing force {mean:?} N, static {reaction:?} N"
    );
    // free decay: the bearing's displacement over 1..6 ms after the release (later the
    // lightly damped torsional modes dominate it)
    let linear = [
        "meshes.stage.model=\"constant\"",
        "meshes.stage.te_amplitudes_m=[0.0]",
        "meshes.stage.contact=\"linear\"",
    ];
    let decay = |c: [f64; 3]| {
        let g = anisotropic_reducer(k, c, &linear);
        let [v, w] = g.assembly.bearings[0].full.map(|f| reduced(&g, f));
        let mut sim = Simulation::new(&g).unwrap();
        sim.set_input_torque(0.0);
        let dt = sim.time_step();
        let mut sum = 0.0;
        for s in 0..(0.03 / dt).round() as usize {
            sim.step().unwrap();
            if s as f64 * dt >= 0.001 && (s as f64 * dt) < 0.006 {
                sum += sim.q()[v].powi(2) + sim.q()[w].powi(2);
            }
        }
        sum.sqrt()
    };
    let (damped, undamped) = (decay([3000.0, 5000.0, 1000.0]), decay([0.0; 3]));
    assert!(undamped > 0.0);
    assert!(
        damped < 0.9 * undamped,
        "bearing motion with dampers {damped:e}, without {undamped:e} (m)"
    );
}

/// The dominant frequency of `x` sampled every `dt` s (Hz): the largest magnitude of its
/// Hann-windowed Fourier sum on a 0.5 Hz grid from `lo` to `hi` Hz.
fn dominant_frequency(x: &[f64], dt: f64, lo: f64, hi: f64) -> f64 {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let w: Vec<f64> = (0..n)
        .map(|k| {
            let h = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / n as f64).cos();
            h * (x[k] - mean)
        })
        .collect();
    let mut best = (0.0, lo);
    let mut f = lo;
    while f <= hi {
        let om = 2.0 * std::f64::consts::PI * f * dt;
        let (mut re, mut im) = (0.0, 0.0);
        // the rotation e^{-i om k} by recurrence
        let (c1, s1) = (om.cos(), om.sin());
        let (mut c, mut s) = (1.0, 0.0);
        for &y in &w {
            re += y * c;
            im -= y * s;
            (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
        }
        let a = re * re + im * im;
        if a > best.0 {
            best = (a, f);
        }
        f += 0.5;
    }
    best.1
}

/// A linear system with a coupling (in the low-rank part: at the input shaft's far end) and
/// an anisotropic bearing (k_yz != 0; constant mesh stiffness, no transmission error, no
/// damping): released from its static deflection, the dominant frequency of the free
/// response of the coupling twist and of the bearing's v is a natural frequency of
/// `gearbox modes` for the same file within 1 %.
#[test]
fn free_response_of_a_coupled_anisotropic_train_has_the_modal_frequencies() {
    let g = coupled_far_end(
        &[
            "meshes.stage.model=\"constant\"",
            "meshes.stage.te_amplitudes_m=[0.0]",
            "meshes.stage.contact=\"linear\"",
            "meshes.stage.damping_ratio=0",
            "damping.mode=\"coefficients\"",
            "damping.alpha_per_s=0",
            "damping.beta_s=0",
            "simulation.time_step_s=5e-6",
        ],
        Some("k_yy_n_per_m = 4e8\nk_zz_n_per_m = 6e8\nk_yz_n_per_m = 1e8"),
    );
    let modes: Vec<f64> = g
        .modes()
        .unwrap()
        .modes
        .iter()
        .map(|m| m.frequency_hz)
        .collect();
    let c = &g.assembly.couplings[0];
    let (ta, tb) = (reduced(&g, c.a[2]), reduced(&g, c.b[2]));
    let bv = reduced(&g, g.assembly.bearings[2].full[0]);
    let mut sim = Simulation::new(&g).unwrap();
    sim.set_input_torque(0.0);
    let dt = sim.time_step();
    let (mut twist, mut lateral) = (Vec::new(), Vec::new());
    // every fourth step (20 us: 25 kHz Nyquist) over 0.1 s
    for s in 0..(0.1 / dt).round() as usize {
        sim.step().unwrap();
        if s % 4 == 0 {
            twist.push(sim.q()[ta] - sim.q()[tb]);
            lateral.push(sim.q()[bv]);
        }
    }
    for (what, x) in [("coupling twist", &twist), ("bearing v", &lateral)] {
        let f = dominant_frequency(x, 4.0 * dt, 50.0, 8000.0);

        let nearest = modes.iter().copied().fold(f64::INFINITY, |m, fm| {
            if (fm - f).abs() < (m - f).abs() {
                fm
            } else {
                m
            }
        });
        assert!(
            rel(f, nearest) < 1e-2,
            "{what}: dominant {f} Hz, nearest natural frequency {nearest} Hz of {modes:?}"
        );
    }
}

/// The energy balance of the torque drive closes (to 1e-8 of the input work) with a coupling
/// in the band and in the low-rank part and an anisotropic damped bearing, for the banded and
/// the dense integrator: the couplings' and the dampers' work are in the accounting.
#[test]
fn energy_balance_closes_with_couplings_and_dampers() {
    use gearbox::dynamics::Integrator;
    let sets = [
        "simulation.drive=\"torque\"",
        "boundary.torsion=\"inertias\"",
    ];
    let bearing =
        "k_yy_n_per_m = 4e8\nk_zz_n_per_m = 6e8\nk_yz_n_per_m = 1e8\nc_yy_n_s_per_m = 300.0\nc_zz_n_s_per_m = 500.0\nc_yz_n_s_per_m = 100.0";
    let in_band = {
        let text = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("systems/coupled.toml"),
        )
        .unwrap()
        .replacen(
            "position_m = 0.01\nstiffness_n_per_m = 5e8",
            &format!("position_m = 0.01\n{bearing}"),
            1,
        );
        let c = Config::from_toml_str(&text, "coupled")
            .unwrap()
            .with_overrides(&sets)
            .unwrap();
        Gearbox::new(&c).unwrap()
    };
    for g in [in_band, coupled_far_end(&sets, Some(bearing))] {
        for integrator in [Integrator::Banded, Integrator::Dense] {
            let mut sim = Simulation::with_integrator(&g, integrator).unwrap();
            let e0 = *sim.energies();
            let t_in = sim.outputs().input_torque_n_m;
            for k in 0..15 {
                if k == 5 {
                    sim.set_input_torque(1.3 * t_in);
                }
                sim.advance(1e-3).unwrap();
            }
            let e = *sim.energies();
            let r = e.input_j - e.output_j - e.damping_j + e.excitation_j
                - (e.kinetic_j + e.potential_j - e0.kinetic_j - e0.potential_j);
            assert!(e.input_j > 0.0 && e.damping_j > 0.0, "{e:?}");
            assert!(
                r.abs() < 1e-8 * e.input_j,
                "{integrator:?}: residual {r} J of {} J",
                e.input_j
            );
        }
    }
}
