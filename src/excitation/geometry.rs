//! Involute spur gear pair geometry: radii, working pressure angle, contact ratio, path of contact.
//!
//! Conventions (ISO 21771 / textbook, e.g. Niemann-Winter, Linke):
//! - pitch radius r = m z / 2, base radius r_b = r cos(alpha), tip radius r_a = r + m (h_a* + x),
//!   root radius r_f = r - m (h_f* - x); the tip shortening that a profile-shifted pair may need
//!   for standard clearance is not applied;
//! - working pressure angle from the zero-backlash condition
//!   inv(alpha_w) = inv(alpha) + 2 tan(alpha) (x1 + x2)/(z1 + z2), or from the given centre distance
//!   a via cos(alpha_w) = a0 cos(alpha) / a with a0 = m (z1 + z2)/2;
//! - length of the path of contact g_alpha = sqrt(r_a1^2 - r_b1^2) + sqrt(r_a2^2 - r_b2^2) - a sin(alpha_w);
//! - transverse contact ratio eps_alpha = g_alpha / p_b, base pitch p_b = pi m cos(alpha).
//!
//! The mesh-cycle position `s` used by all mesh-stiffness models is measured from point A, the
//! start of the path of contact (pinion root side, gear tip), in base pitches: a tooth pair that
//! enters contact at s = 0 is at distance `g_A + u p_b` from the pinion's tangency point T1 when it
//! has rolled `u` base pitches (0 <= u <= eps_alpha).

use serde::{Deserialize, Serialize};

use super::error::{require_finite, require_positive, ExcitationError, Result};

/// Which member of the pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Member {
    /// The pinion (driving gear, subscript 1).
    Pinion,
    /// The gear (driven wheel, subscript 2).
    Gear,
}

/// Raw input of a spur gear pair (validated by [`SpurPairGeometry::new`]).
///
/// `Default` is the paper's first stage (Table 2: z = 36/90, m = 1.5 mm, 20 deg, b = 12 mm),
/// standard full-depth basic rack (h_a* = 1, h_f* = 1.25, rho_f* = 0.38), no profile shift,
/// standard centre distance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpurPairParams {
    /// Number of teeth of the pinion (-).
    pub z_pinion: u32,
    /// Number of teeth of the gear (-).
    pub z_gear: u32,
    /// Module m (m), e.g. 1.5e-3.
    pub module_m: f64,
    /// Reference (generating) pressure angle alpha (rad), e.g. 20 deg = 0.349 rad.
    pub pressure_angle_rad: f64,
    /// Face width b (m), e.g. 12e-3.
    pub face_width_m: f64,
    /// Addendum coefficient h_a* (-), addendum = h_a* m; default 1.0.
    pub addendum_coeff: f64,
    /// Dedendum coefficient h_f* (-), dedendum = h_f* m; default 1.25.
    pub dedendum_coeff: f64,
    /// Root fillet radius coefficient of the basic rack rho_f* (-), fillet radius = rho_f* m;
    /// default 0.38. Used for the involute form circle (start of the generated involute).
    pub root_fillet_coeff: f64,
    /// Profile shift coefficient of the pinion x1 (-); default 0.
    pub shift_pinion: f64,
    /// Profile shift coefficient of the gear x2 (-); default 0.
    pub shift_gear: f64,
    /// Operating centre distance a (m); `None` = zero-backlash distance from the shifts
    /// (the standard distance m (z1 + z2)/2 without shift).
    pub centre_distance_m: Option<f64>,
}

impl SpurPairParams {
    /// The paper's first stage: z = 36 / 90 (Table 2).
    pub fn paper_stage1() -> Self {
        SpurPairParams {
            z_pinion: 36,
            z_gear: 90,
            module_m: 1.5e-3,
            pressure_angle_rad: 20f64.to_radians(),
            face_width_m: 12e-3,
            addendum_coeff: 1.0,
            dedendum_coeff: 1.25,
            root_fillet_coeff: 0.38,
            shift_pinion: 0.0,
            shift_gear: 0.0,
            centre_distance_m: None,
        }
    }

    /// The paper's second stage: z = 29 / 100 (Table 2), otherwise as stage 1.
    pub fn paper_stage2() -> Self {
        SpurPairParams {
            z_pinion: 29,
            z_gear: 100,
            ..Self::paper_stage1()
        }
    }
}

impl Default for SpurPairParams {
    fn default() -> Self {
        Self::paper_stage1()
    }
}

/// Involute function inv(a) = tan(a) - a.
pub fn involute(angle_rad: f64) -> f64 {
    angle_rad.tan() - angle_rad
}

/// Inverse of the involute function on (0, pi/2), by Newton iteration (|error| < 1e-14 rad).
pub fn inverse_involute(value: f64) -> f64 {
    // Starting guess from inv(a) ~ a^3/3 (exact to ~5 % up to 40 deg), then Newton on tan(a) - a.
    let mut a = (3.0 * value.max(0.0)).cbrt().min(1.4);
    for _ in 0..60 {
        let t = a.tan();
        let f = t - a - value;
        let df = t * t;
        if df == 0.0 {
            break;
        }
        let step = f / df;
        a -= step;
        a = a.clamp(1e-12, 1.5);
        if step.abs() < 1e-15 {
            break;
        }
    }
    a
}

/// Geometry of one member of the pair (all lengths in m, angles in rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothGeometry {
    /// Number of teeth (-).
    pub z: u32,
    /// Profile shift coefficient (-).
    pub shift: f64,
    /// Pitch (reference) radius r = m z / 2 (m).
    pub pitch_radius: f64,
    /// Base radius r_b = r cos(alpha) (m).
    pub base_radius: f64,
    /// Tip radius r_a = r + m (h_a* + x) (m).
    pub tip_radius: f64,
    /// Root radius r_f = r - m (h_f* - x) (m).
    pub root_radius: f64,
    /// Radius where the rack-generated involute begins (start of the root fillet) (m):
    /// sqrt(r_b^2 + (r sin(alpha) - h_l / sin(alpha))^2), h_l = (h_f* - rho_f* (1 - sin alpha) - x) m;
    /// the base radius when that bracket is negative (undercut).
    pub form_radius: f64,
    /// Half angular tooth thickness at the base circle,
    /// theta_b = pi/(2z) + 2 x tan(alpha)/z + inv(alpha) (rad).
    pub half_angle_base: f64,
}

impl ToothGeometry {
    /// Half angular tooth thickness at radius `r` >= r_b on the involute (rad):
    /// theta(r) = theta_b - inv(arccos(r_b / r)).
    pub fn half_angle_at(&self, radius_m: f64) -> f64 {
        let c = (self.base_radius / radius_m).min(1.0);
        self.half_angle_base - involute(c.acos())
    }

    /// Minimum number of teeth free of undercut when generated by the basic rack,
    /// z_min = 2 (h_a* - x) / sin^2(alpha) (-), for this member's shift.
    fn undercut_limit(addendum_coeff: f64, shift: f64, alpha: f64) -> f64 {
        2.0 * (addendum_coeff - shift) / alpha.sin().powi(2)
    }
}

/// Validated involute spur gear pair (external gearing).
///
/// Construct with [`SpurPairGeometry::new`]; the constructor rejects undercut teeth, pointed
/// tips, contact ratios below 1 and contact below the involute form circle.
#[derive(Debug, Clone, PartialEq)]
pub struct SpurPairGeometry {
    params: SpurPairParams,
    pinion: ToothGeometry,
    gear: ToothGeometry,
    working_pressure_angle: f64,
    centre_distance: f64,
    base_pitch: f64,
    path_of_contact: f64,
    contact_ratio: f64,
    /// Distance T1-A along the line of action (m).
    start_of_contact: f64,
}

impl SpurPairGeometry {
    /// Validates `params` and derives the pair geometry.
    ///
    /// Errors name the parameter, its value and the rule, e.g.
    /// `geometry.z_pinion = 14: must be >= z_min = 17.097 (2 (h_a* - x) / sin^2 alpha) to avoid undercut`.
    pub fn new(params: SpurPairParams) -> Result<Self> {
        let p = &params;
        let g = |name: &str| format!("geometry.{name}");
        require_positive(&g("module_m"), p.module_m)?;
        require_positive(&g("face_width_m"), p.face_width_m)?;
        if !(p.pressure_angle_rad.is_finite()
            && p.pressure_angle_rad > 0.0
            && p.pressure_angle_rad < 45f64.to_radians())
        {
            return Err(ExcitationError::invalid(
                g("pressure_angle_rad"),
                p.pressure_angle_rad,
                "must be in (0, pi/4) rad",
            ));
        }
        require_positive(&g("addendum_coeff"), p.addendum_coeff)?;
        require_positive(&g("dedendum_coeff"), p.dedendum_coeff)?;
        if p.dedendum_coeff <= p.addendum_coeff {
            return Err(ExcitationError::invalid(
                g("dedendum_coeff"),
                p.dedendum_coeff,
                format!(
                    "must be > addendum_coeff = {} (tip clearance)",
                    p.addendum_coeff
                ),
            ));
        }
        let alpha = p.pressure_angle_rad;
        if !(p.root_fillet_coeff.is_finite()
            && p.root_fillet_coeff >= 0.0
            && p.root_fillet_coeff * (1.0 - alpha.sin())
                <= p.dedendum_coeff - p.addendum_coeff + 1e-3)
        {
            return Err(ExcitationError::invalid(
                g("root_fillet_coeff"),
                p.root_fillet_coeff,
                format!(
                    "must be in [0, (h_f* - h_a*)/(1 - sin alpha) = {:.4}] (fillet within the clearance, 1e-3 tolerance)",
                    (p.dedendum_coeff - p.addendum_coeff) / (1.0 - alpha.sin())
                ),
            ));
        }
        require_finite(&g("shift_pinion"), p.shift_pinion)?;
        require_finite(&g("shift_gear"), p.shift_gear)?;
        for (name, z) in [("z_pinion", p.z_pinion), ("z_gear", p.z_gear)] {
            if z < 5 {
                return Err(ExcitationError::invalid(g(name), z, "must be >= 5"));
            }
        }
        for (name, z, x) in [
            ("z_pinion", p.z_pinion, p.shift_pinion),
            ("z_gear", p.z_gear, p.shift_gear),
        ] {
            let zmin = ToothGeometry::undercut_limit(p.addendum_coeff, x, alpha);
            if (z as f64) < zmin - 1e-9 {
                return Err(ExcitationError::invalid(
                    g(name),
                    z,
                    format!(
                        "must be >= z_min = {zmin:.3} (2 (h_a* - x) / sin^2 alpha, x = {x}) to avoid undercut"
                    ),
                ));
            }
        }

        let m = p.module_m;
        let tooth = |z: u32, x: f64| -> ToothGeometry {
            let r = m * z as f64 / 2.0;
            let rb = r * alpha.cos();
            let h_l = (p.dedendum_coeff - p.root_fillet_coeff * (1.0 - alpha.sin()) - x) * m;
            let lever = r * alpha.sin() - h_l / alpha.sin();
            let form = if lever > 0.0 {
                (rb * rb + lever * lever).sqrt()
            } else {
                rb
            };
            ToothGeometry {
                z,
                shift: x,
                pitch_radius: r,
                base_radius: rb,
                tip_radius: r + m * (p.addendum_coeff + x),
                root_radius: r - m * (p.dedendum_coeff - x),
                form_radius: form,
                half_angle_base: std::f64::consts::PI / (2.0 * z as f64)
                    + 2.0 * x * alpha.tan() / z as f64
                    + involute(alpha),
            }
        };
        let pinion = tooth(p.z_pinion, p.shift_pinion);
        let gear = tooth(p.z_gear, p.shift_gear);

        for (name, t) in [("z_pinion", &pinion), ("z_gear", &gear)] {
            let tip_half = t.half_angle_at(t.tip_radius);
            if tip_half <= 0.0 {
                return Err(ExcitationError::invalid(
                    g(name),
                    t.z,
                    format!(
                        "gives a pointed tooth (tip half-angle {tip_half:.4} rad <= 0): reduce the shift or the addendum"
                    ),
                ));
            }
        }

        let a0 = m * (p.z_pinion + p.z_gear) as f64 / 2.0;
        let (alpha_w, a) = match p.centre_distance_m {
            Some(a) => {
                require_positive(&g("centre_distance_m"), a)?;
                let c = a0 * alpha.cos() / a;
                if c >= 1.0 {
                    return Err(ExcitationError::invalid(
                        g("centre_distance_m"),
                        a,
                        format!(
                            "must be > r_b1 + r_b2 = {:.6} m",
                            pinion.base_radius + gear.base_radius
                        ),
                    ));
                }
                (c.acos(), a)
            }
            None => {
                let inv_w = involute(alpha)
                    + 2.0 * alpha.tan() * (p.shift_pinion + p.shift_gear)
                        / (p.z_pinion + p.z_gear) as f64;
                if inv_w <= 0.0 {
                    return Err(ExcitationError::invalid(
                        g("shift_pinion + shift_gear"),
                        p.shift_pinion + p.shift_gear,
                        "gives a working pressure angle <= 0",
                    ));
                }
                let aw = inverse_involute(inv_w);
                (aw, a0 * alpha.cos() / aw.cos())
            }
        };

        let base_pitch = std::f64::consts::PI * m * alpha.cos();
        let tan_len = |t: &ToothGeometry| (t.tip_radius.powi(2) - t.base_radius.powi(2)).sqrt();
        let line = a * alpha_w.sin(); // T1 T2
        let path = tan_len(&pinion) + tan_len(&gear) - line;
        let eps = path / base_pitch;
        if eps.is_nan() || eps < 1.0 {
            return Err(ExcitationError::invalid(
                "geometry.contact_ratio",
                format!("{eps:.4}"),
                "must be >= 1 (continuous contact)",
            ));
        }
        let start = line - tan_len(&gear); // T1 A
        let end = tan_len(&pinion); // T1 E
                                    // Contact must stay on the generated involutes (above the form circles).
        let r_start_pinion = (pinion.base_radius.powi(2) + start.max(0.0).powi(2)).sqrt();
        let r_start_gear = (gear.base_radius.powi(2) + (line - end).max(0.0).powi(2)).sqrt();
        if start <= 0.0 || r_start_pinion < pinion.form_radius - 1e-12 {
            return Err(ExcitationError::invalid(
                "geometry.z_gear",
                p.z_gear,
                format!(
                    "gear tip reaches the pinion at r = {:.6} m, below its involute form radius {:.6} m (tip interference)",
                    r_start_pinion, pinion.form_radius
                ),
            ));
        }
        if line - end <= 0.0 || r_start_gear < gear.form_radius - 1e-12 {
            return Err(ExcitationError::invalid(
                "geometry.z_pinion",
                p.z_pinion,
                format!(
                    "pinion tip reaches the gear at r = {:.6} m, below its involute form radius {:.6} m (tip interference)",
                    r_start_gear, gear.form_radius
                ),
            ));
        }

        Ok(SpurPairGeometry {
            params,
            pinion,
            gear,
            working_pressure_angle: alpha_w,
            centre_distance: a,
            base_pitch,
            path_of_contact: path,
            contact_ratio: eps,
            start_of_contact: start,
        })
    }

    /// The validated input.
    pub fn params(&self) -> &SpurPairParams {
        &self.params
    }

    /// Geometry of one member.
    pub fn tooth(&self, member: Member) -> &ToothGeometry {
        match member {
            Member::Pinion => &self.pinion,
            Member::Gear => &self.gear,
        }
    }

    /// Pitch radius m z / 2 (m).
    pub fn pitch_radius(&self, member: Member) -> f64 {
        self.tooth(member).pitch_radius
    }

    /// Base radius r cos(alpha) (m).
    pub fn base_radius(&self, member: Member) -> f64 {
        self.tooth(member).base_radius
    }

    /// Tip radius r + m (h_a* + x) (m).
    pub fn tip_radius(&self, member: Member) -> f64 {
        self.tooth(member).tip_radius
    }

    /// Root radius r - m (h_f* - x) (m).
    pub fn root_radius(&self, member: Member) -> f64 {
        self.tooth(member).root_radius
    }

    /// Face width b (m).
    pub fn face_width(&self) -> f64 {
        self.params.face_width_m
    }

    /// Module m (m).
    pub fn module(&self) -> f64 {
        self.params.module_m
    }

    /// Reference pressure angle alpha (rad).
    pub fn pressure_angle(&self) -> f64 {
        self.params.pressure_angle_rad
    }

    /// Working (operating) pressure angle alpha_w (rad).
    pub fn working_pressure_angle(&self) -> f64 {
        self.working_pressure_angle
    }

    /// Operating centre distance a (m).
    pub fn centre_distance(&self) -> f64 {
        self.centre_distance
    }

    /// Base pitch p_b = pi m cos(alpha) (m).
    pub fn base_pitch(&self) -> f64 {
        self.base_pitch
    }

    /// Length of the path of contact g_alpha (m).
    pub fn path_of_contact(&self) -> f64 {
        self.path_of_contact
    }

    /// Transverse contact ratio eps_alpha = g_alpha / p_b (-).
    pub fn contact_ratio(&self) -> f64 {
        self.contact_ratio
    }

    /// Gear ratio u = z_gear / z_pinion (-).
    pub fn ratio(&self) -> f64 {
        self.params.z_gear as f64 / self.params.z_pinion as f64
    }

    /// Minimum undercut-free tooth number z_min = 2 (h_a* - x)/sin^2(alpha) for `member`'s shift (-).
    pub fn undercut_min_teeth(&self, member: Member) -> f64 {
        ToothGeometry::undercut_limit(
            self.params.addendum_coeff,
            self.tooth(member).shift,
            self.params.pressure_angle_rad,
        )
    }

    /// Distance from the pinion's tangency point T1 to the start of contact A along the line
    /// of action (m).
    pub fn start_of_contact(&self) -> f64 {
        self.start_of_contact
    }

    /// Length T1 T2 of the line of action between the tangency points, a sin(alpha_w) (m).
    pub fn line_of_action_length(&self) -> f64 {
        self.centre_distance * self.working_pressure_angle.sin()
    }

    /// Contact radii (r_pinion, r_gear) (m) of a tooth pair that has rolled `u` base pitches
    /// since entering contact at A (0 <= u <= eps_alpha; values outside are extrapolated along
    /// the line of action).
    pub fn contact_radii(&self, u: f64) -> (f64, f64) {
        let g1 = self.start_of_contact + u * self.base_pitch;
        let g2 = self.line_of_action_length() - g1;
        (
            (self.pinion.base_radius.powi(2) + g1 * g1).sqrt(),
            (self.gear.base_radius.powi(2) + g2 * g2).sqrt(),
        )
    }

    /// Roll position (base pitches since A) of the pitch point (-).
    pub fn pitch_point_position(&self) -> f64 {
        (self.pinion.base_radius * self.working_pressure_angle.tan() - self.start_of_contact)
            / self.base_pitch
    }
}

/// Converts a pinion rotation angle (rad) to the mesh-cycle position s in [0, 1) (-):
/// s = frac(z_pinion angle / (2 pi) + phase), `phase` in mesh cycles (-).
pub fn mesh_position(pinion_angle_rad: f64, z_pinion: u32, phase_cycles: f64) -> f64 {
    let s = z_pinion as f64 * pinion_angle_rad / std::f64::consts::TAU + phase_cycles;
    let f = s - s.floor();
    if f >= 1.0 {
        0.0
    } else {
        f
    }
}
