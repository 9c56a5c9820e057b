//! Gear mesh element: a spring along the line of action (seed Section 3.2).

/// Line-of-action projection vector of a spur pair, seed Section 3.2:
/// u = [sin a, cos a, -r_p, -sin a, -cos a, -r_g] on [v_p, w_p, theta_p, v_g, w_g, theta_g],
/// with `a` the direction angle of the line of action (rad; alpha for stage 1, alpha_2 =
/// beta - pi/2 + alpha for stage 2) and r_p, r_g the base radii (m).
/// The mesh stiffness matrix is K_m = k_m u u^T.
pub fn line_of_action(
    direction_rad: f64,
    base_radius_pinion_m: f64,
    base_radius_gear_m: f64,
) -> [f64; 6] {
    let (s, c) = direction_rad.sin_cos();
    [s, c, -base_radius_pinion_m, -s, -c, -base_radius_gear_m]
}

/// Mesh deflection along the line of action, delta = sigma u^T q - e (m): `sigma` = +-1 picks
/// the active flank so that a driving torque compresses the mesh (positive force), `e` the
/// transmission error (m).
pub fn deflection(u: &[f64; 6], q: &[f64; 6], sigma: f64, transmission_error_m: f64) -> f64 {
    sigma * u.iter().zip(q).map(|(a, b)| a * b).sum::<f64>() - transmission_error_m
}
