//! Mesh stiffness by the potential-energy method (Yang and Lin 1987; Tian 2004; Chaari et al.
//! 2009; Liang, Zuo and Pandey 2014) with the gear-body (fillet-foundation) term of
//! Sainsot, Velex and Duverger (2004, J. Mech. Design 126: 748-752).
//!
//! Each tooth is a non-uniform cantilever on the gear body. In the tooth frame (centreline = y
//! axis, gear centre at the origin) the contact point on the involute at radius r_c is
//! (x_P, y_P) = r_c (sin theta_c, cos theta_c), theta_c = theta_b - inv(alpha_c),
//! alpha_c = arccos(r_b / r_c), theta_b = pi/(2z) + 2 x tan(alpha)/z + inv(alpha). The normal
//! force F along the line of action makes the angle alpha_1 = alpha_c - theta_c with the
//! normal to the centreline: bending/shear part F cos(alpha_1), compression F sin(alpha_1).
//! With the chordal half-thickness h(y) and section area A = 2 h b, I = 2 h^3 b / 3:
//!
//! - bending  1/k_b = int_{y_root}^{y_P} [(y_P - y) cos(alpha_1) - x_P sin(alpha_1)]^2 / (E I) dy
//! - shear    1/k_s = int 1.2 cos^2(alpha_1) / (G A) dy
//! - axial    1/k_a = int sin^2(alpha_1) / (E A) dy
//! - foundation (Sainsot et al. 2004, eq. 6)
//!   1/k_f = cos^2(alpha_1)/(E b) [L* (u_f/S_f)^2 + M* (u_f/S_f) + P* (1 + Q* tan^2(alpha_1))],
//!   u_f = y_P - x_P tan(alpha_1) - r_f (where the force line crosses the centreline, measured
//!   from the root circle), S_f = 2 r_f theta_f (root thickness), and
//!   X* = A_i/theta_f^2 + B_i h_fi^2 + C_i h_fi/theta_f + D_i/theta_f + E_i h_fi + F_i with
//!   h_fi = r_f / r_int (r_int: bore radius) and theta_f the half angular thickness at the root;
//! - Hertz contact (constant along the path) k_h = pi E b / (4 (1 - nu^2)).
//!
//! Tooth shape used in the beam integrals: where the root circle lies below the base circle
//! (z below about 42 for the standard rack: both pinions here), the involute starts at the base
//! circle and the flank continues down to the root circle along the radial line through the
//! involute origin (constant angular half-thickness theta_b; this line is the involute's own
//! tangent at the base circle); where the root circle lies above the base circle (both wheels
//! here), the involute is taken from the root circle. The trochoidal fillet is not modelled in
//! the beam: its flexibility is in the Sainsot foundation term.
//!
//! The pair stiffness is 1/k_pair = 1/k_h + sum over both teeth of (1/k_b + 1/k_s + 1/k_a + 1/k_f);
//! pairs in contact act in parallel: k(s) = sum_j k_pair(s + j) over the pairs with
//! 0 <= s + j < eps (see [`super::mesh_stiffness`] for the position convention). The single-pair
//! curve is tabulated at construction on a uniform grid in u in [0, eps]; evaluation is two table
//! look-ups, allocation-free, exact about where one or two pairs are in contact.

use serde::{Deserialize, Serialize};

use super::error::{require_positive, ExcitationError, Result};
use super::geometry::{involute, Member, SpurPairGeometry, ToothGeometry};
use super::mesh_stiffness::{wrap_unit, MeshStiffnessModel};

/// Sainsot, Velex and Duverger (2004) Table 1 coefficients [A_i, B_i, C_i, D_i, E_i, F_i]
/// of L*, M*, P*, Q* (rows), as functions of h_fi = r_f / r_int and theta_f (rad).
#[rustfmt::skip]
pub const SAINSOT_COEFFS: [[f64; 6]; 4] = [
    //  A_i          B_i          C_i          D_i          E_i       F_i
    [-5.574e-5,  -1.9986e-3,  -2.3015e-4,   4.7702e-3,   0.0271,   6.8045], // L*
    [60.111e-5,   28.100e-3,  -83.431e-4,  -9.9256e-3,   0.1624,   0.9086], // M*
    [-50.952e-5, 185.50e-3,     0.0538e-4,  53.300e-3,   0.2895,   0.9236], // P*
    [-6.2042e-5,   9.0889e-3,  -4.0964e-4,   7.8297e-3, -0.1472,   0.6904], // Q*
];

/// Sainsot polynomial X* = A/theta_f^2 + B h^2 + C h/theta_f + D/theta_f + E h + F.
pub fn sainsot_coefficient(row: &[f64; 6], h_fi: f64, theta_f: f64) -> f64 {
    row[0] / (theta_f * theta_f)
        + row[1] * h_fi * h_fi
        + row[2] * h_fi / theta_f
        + row[3] / theta_f
        + row[4] * h_fi
        + row[5]
}

/// Elastic state assumed for the tooth beam and the gear body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PlaneCondition {
    /// Plane stress: modulus E (narrow teeth; the convention of Yang-Lin, Tian, Chaari).
    PlaneStress,
    /// Plane strain: modulus E/(1 - nu^2) (wide teeth, b/m > ~5).
    PlaneStrain,
}

/// Inputs of the potential-energy model. `Default`: steel E = 2.1e11 Pa, nu = 0.3, bores of
/// 12.5 mm radius (the paper's shafts), plane stress, foundation included, 2000 intervals.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PotentialEnergyParams {
    /// Young's modulus E (Pa).
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio nu (-).
    pub poisson_ratio: f64,
    /// Bore (inner rim) radius of the pinion body r_int (m), for the Sainsot term.
    pub bore_radius_pinion_m: f64,
    /// Bore (inner rim) radius of the gear body r_int (m), for the Sainsot term.
    pub bore_radius_gear_m: f64,
    /// Plane stress or plane strain modulus for the beam and body terms.
    pub plane_condition: PlaneCondition,
    /// Include the fillet-foundation (gear body) flexibility.
    pub include_foundation: bool,
    /// Intervals of the single-pair table along the path of contact (-), >= 16.
    pub intervals: usize,
}

impl Default for PotentialEnergyParams {
    fn default() -> Self {
        PotentialEnergyParams {
            youngs_modulus_pa: 2.1e11,
            poisson_ratio: 0.3,
            bore_radius_pinion_m: 12.5e-3,
            bore_radius_gear_m: 12.5e-3,
            plane_condition: PlaneCondition::PlaneStress,
            include_foundation: true,
            intervals: 2000,
        }
    }
}

/// Compliances (m/N) of one tooth at one contact point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ToothCompliance {
    /// Bending 1/k_b (m/N).
    pub bending: f64,
    /// Shear 1/k_s (m/N).
    pub shear: f64,
    /// Axial compression 1/k_a (m/N).
    pub axial: f64,
    /// Fillet foundation (gear body) 1/k_f (m/N).
    pub foundation: f64,
}

impl ToothCompliance {
    /// Sum of the four terms (m/N).
    pub fn total(&self) -> f64 {
        self.bending + self.shear + self.axial + self.foundation
    }
}

/// Compliances (m/N) of one tooth pair at one position along the path of contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairCompliance {
    /// Hertz contact 1/k_h (m/N).
    pub hertz: f64,
    /// Pinion tooth.
    pub pinion: ToothCompliance,
    /// Gear tooth.
    pub gear: ToothCompliance,
}

impl PairCompliance {
    /// Pair stiffness 1/(sum of compliances) (N/m).
    pub fn stiffness(&self) -> f64 {
        1.0 / (self.hertz + self.pinion.total() + self.gear.total())
    }
}

/// Beam and body data of one tooth (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
struct ToothBeam {
    rb: f64,
    rf: f64,
    theta_b: f64,
    theta_f: f64,
    b: f64,
    e: f64,
    g: f64,
    /// L*, M*, P*, Q*.
    body: [f64; 4],
    foundation: bool,
}

/// 5-point Gauss-Legendre nodes and weights on [-1, 1].
#[rustfmt::skip]
const GL5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// Composite 5-point Gauss-Legendre integral of `f` over [a, b] with `panels` panels.
fn integrate(a: f64, b: f64, panels: usize, mut f: impl FnMut(f64) -> [f64; 3]) -> [f64; 3] {
    let mut acc = [0.0; 3];
    if b <= a {
        return acc;
    }
    let h = (b - a) / panels as f64;
    for p in 0..panels {
        let mid = a + (p as f64 + 0.5) * h;
        for &(x, w) in GL5.iter() {
            let v = f(mid + 0.5 * h * x);
            for i in 0..3 {
                acc[i] += 0.5 * h * w * v[i];
            }
        }
    }
    acc
}

impl ToothBeam {
    fn new(
        t: &ToothGeometry,
        b: f64,
        e: f64,
        nu: f64,
        bore: f64,
        foundation: bool,
        name: &str,
    ) -> Result<Self> {
        let theta_b = t.half_angle_base;
        let theta_f = if t.root_radius <= t.base_radius {
            theta_b
        } else {
            t.half_angle_at(t.root_radius)
        };
        let mut body = [0.0; 4];
        if foundation {
            if !(bore.is_finite() && bore > 0.0 && bore < t.root_radius) {
                return Err(ExcitationError::invalid(
                    format!("potential_energy.bore_radius_{name}_m"),
                    bore,
                    format!(
                        "must be in (0, r_f = {:.6} m) for the Sainsot gear-body term",
                        t.root_radius
                    ),
                ));
            }
            let h_fi = t.root_radius / bore;
            for (i, row) in SAINSOT_COEFFS.iter().enumerate() {
                body[i] = sainsot_coefficient(row, h_fi, theta_f);
            }
        }
        Ok(ToothBeam {
            rb: t.base_radius,
            rf: t.root_radius,
            theta_b,
            theta_f,
            b,
            e,
            g: e / (2.0 * (1.0 + nu)),
            body,
            foundation,
        })
    }

    /// Compliances for contact at radius `rc` (m) on this tooth's involute.
    fn compliance(&self, rc: f64) -> ToothCompliance {
        let alpha_c = (self.rb / rc).min(1.0).acos();
        let theta_c = self.theta_b - involute(alpha_c);
        let a1 = alpha_c - theta_c;
        let (s1, c1) = a1.sin_cos();
        let xp = rc * theta_c.sin();
        let yp = rc * theta_c.cos();
        let (b, e, g) = (self.b, self.e, self.g);
        let integrand = |y: f64, h: f64, dy: f64| -> [f64; 3] {
            let arm = (yp - y) * c1 - xp * s1;
            let area = 2.0 * h * b;
            let inertia = 2.0 * h * h * h * b / 3.0;
            [
                arm * arm / (e * inertia) * dy,
                1.2 * c1 * c1 / (g * area) * dy,
                s1 * s1 / (e * area) * dy,
            ]
        };
        let mut total = [0.0; 3];
        // Radial flank between root and base circle.
        let r_inv0 = if self.rf < self.rb {
            let (st, ct) = self.theta_b.sin_cos();
            let part = integrate(self.rf, self.rb.min(rc), 8, |r| {
                integrand(r * ct, r * st, ct)
            });
            for i in 0..3 {
                total[i] += part[i];
            }
            self.rb
        } else {
            self.rf
        };
        // Involute flank from its start to the contact point, parameter alpha_r.
        let a0 = (self.rb / r_inv0).min(1.0).acos();
        if alpha_c > a0 {
            let rb = self.rb;
            let tb = self.theta_b;
            let part = integrate(a0, alpha_c, 24, |a| {
                let (sa, ca) = a.sin_cos();
                let r = rb / ca;
                let th = tb - involute(a);
                let (st, ct) = th.sin_cos();
                let ta = sa / ca;
                let dy = rb * sa / (ca * ca) * ct + r * st * ta * ta;
                integrand(r * ct, r * st, dy)
            });
            for i in 0..3 {
                total[i] += part[i];
            }
        }
        let foundation = if self.foundation {
            let [l, m, p, q] = self.body;
            let uf = yp - xp * s1 / c1 - self.rf;
            let sf = 2.0 * self.rf * self.theta_f;
            let ratio = uf / sf;
            let t1 = s1 / c1;
            c1 * c1 / (e * b) * (l * ratio * ratio + m * ratio + p * (1.0 + q * t1 * t1))
        } else {
            0.0
        };
        ToothCompliance {
            bending: total[0],
            shear: total[1],
            axial: total[2],
            foundation,
        }
    }
}

/// Potential-energy mesh stiffness of one gear pair, tabulated over the path of contact.
#[derive(Debug, Clone, PartialEq)]
pub struct PotentialEnergyStiffness {
    geometry: SpurPairGeometry,
    pinion: ToothBeam,
    gear: ToothBeam,
    hertz_compliance: f64,
    contact_ratio: f64,
    /// Single-pair stiffness (N/m) at u_i = i eps / intervals, i = 0..=intervals.
    pair: Vec<f64>,
    inv_du: f64,
    mean: f64,
    min: f64,
    max: f64,
}

impl PotentialEnergyStiffness {
    /// Builds the model for `geometry` and material/body data `params` (precomputes the table).
    pub fn new(geometry: &SpurPairGeometry, params: &PotentialEnergyParams) -> Result<Self> {
        let e0 = params.youngs_modulus_pa;
        require_positive("potential_energy.youngs_modulus_pa", e0)?;
        let nu = params.poisson_ratio;
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(ExcitationError::invalid(
                "potential_energy.poisson_ratio",
                nu,
                "must be in (-1, 0.5)",
            ));
        }
        if params.intervals < 16 {
            return Err(ExcitationError::invalid(
                "potential_energy.intervals",
                params.intervals,
                "must be >= 16",
            ));
        }
        let eps = geometry.contact_ratio();
        let e = match params.plane_condition {
            PlaneCondition::PlaneStress => e0,
            PlaneCondition::PlaneStrain => e0 / (1.0 - nu * nu),
        };
        let b = geometry.face_width();
        let pinion = ToothBeam::new(
            geometry.tooth(Member::Pinion),
            b,
            e,
            nu,
            params.bore_radius_pinion_m,
            params.include_foundation,
            "pinion",
        )?;
        let gear = ToothBeam::new(
            geometry.tooth(Member::Gear),
            b,
            e,
            nu,
            params.bore_radius_gear_m,
            params.include_foundation,
            "gear",
        )?;
        let hertz_compliance = 4.0 * (1.0 - nu * nu) / (std::f64::consts::PI * e0 * b);
        let n = params.intervals;
        let du = eps / n as f64;
        let mut model = PotentialEnergyStiffness {
            geometry: geometry.clone(),
            pinion,
            gear,
            hertz_compliance,
            contact_ratio: eps,
            pair: Vec::with_capacity(n + 1),
            inv_du: 1.0 / du,
            mean: 0.0,
            min: 0.0,
            max: 0.0,
        };
        for i in 0..=n {
            let k = model.pair_compliance(i as f64 * du).stiffness();
            model.pair.push(k);
        }
        // Mean over one cycle = integral of the single-pair curve over the path: over one
        // cycle the pairs j = 0, 1, .. cover u = s + j in [0, eps) exactly once.
        let mut integral = 0.0;
        for i in 0..n {
            integral += 0.5 * (model.pair[i] + model.pair[i + 1]) * du;
        }
        model.mean = integral;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let m = 4 * n;
        let jump = eps - eps.floor();
        let probes =
            (0..m)
                .map(|i| i as f64 / m as f64)
                .chain([jump, (jump - 1e-12).max(0.0), 1.0 - 1e-12]);
        for s in probes {
            let k = model.stiffness_at(s);
            lo = lo.min(k);
            hi = hi.max(k);
        }
        model.min = lo;
        model.max = hi;
        Ok(model)
    }

    /// Compliances of a tooth pair that has rolled `u` base pitches since entering contact
    /// (0 <= u <= eps), computed directly (allocation-free, not for the time loop: ~500
    /// integrand evaluations).
    pub fn pair_compliance(&self, u: f64) -> PairCompliance {
        let (r1, r2) = self.geometry.contact_radii(u);
        PairCompliance {
            hertz: self.hertz_compliance,
            pinion: self.pinion.compliance(r1),
            gear: self.gear.compliance(r2),
        }
    }

    /// Single-pair stiffness (N/m) at roll position `u` in [0, eps] (table interpolation);
    /// 0 outside the path of contact.
    pub fn pair_stiffness(&self, u: f64) -> f64 {
        if !(0.0..=self.contact_ratio).contains(&u) {
            return 0.0;
        }
        let t = u * self.inv_du;
        let n = self.pair.len() - 1;
        let i = (t as usize).min(n - 1);
        let f = t - i as f64;
        self.pair[i] + (self.pair[i + 1] - self.pair[i]) * f
    }

    /// Number of tooth pairs in contact at `s` (-).
    pub fn pairs_in_contact(&self, s: f64) -> usize {
        let s = wrap_unit(s);
        let mut count = 0;
        let mut u = s;
        while u < self.contact_ratio {
            count += 1;
            u += 1.0;
        }
        count
    }

    /// Share of the cycle with two pairs in contact, eps - 1 for 1 <= eps < 2 (-).
    pub fn double_contact_share(&self) -> f64 {
        self.contact_ratio - self.contact_ratio.floor()
    }

    /// Contact ratio eps (-).
    pub fn contact_ratio(&self) -> f64 {
        self.contact_ratio
    }

    /// Hertz contact stiffness k_h = pi E b / (4 (1 - nu^2)) (N/m).
    pub fn hertz_stiffness(&self) -> f64 {
        1.0 / self.hertz_compliance
    }

    /// The Sainsot coefficients [L*, M*, P*, Q*] and theta_f (rad) of `member`
    /// (zeros when the foundation term is off).
    pub fn body_coefficients(&self, member: Member) -> ([f64; 4], f64) {
        let t = match member {
            Member::Pinion => &self.pinion,
            Member::Gear => &self.gear,
        };
        (t.body, t.theta_f)
    }

    /// The gear pair geometry used.
    pub fn geometry(&self) -> &SpurPairGeometry {
        &self.geometry
    }
}

impl MeshStiffnessModel for PotentialEnergyStiffness {
    fn stiffness_at(&self, s: f64) -> f64 {
        let s = wrap_unit(s);
        let mut k = 0.0;
        let mut u = s;
        while u < self.contact_ratio {
            k += self.pair_stiffness(u);
            u += 1.0;
        }
        k
    }
    fn mean(&self) -> f64 {
        self.mean
    }
    fn max(&self) -> f64 {
        self.max
    }
    fn min(&self) -> f64 {
        self.min
    }
}
