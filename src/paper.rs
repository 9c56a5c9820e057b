//! The paper's published numbers (seed `000_2e2b2ad1c2d1e4f1.txt`), in one place, for
//! side-by-side reports. Nothing here feeds the model.

/// Table 4 / Table 6 "flexible": first twenty natural frequencies (Hz).
pub const TABLE4_FREQUENCIES_HZ: [f64; 20] = [
    128.0, 205.0, 1483.0, 1595.0, 1603.0, 1760.0, 2908.0, 3231.0, 4587.0, 6484.0, 6689.0, 6691.0,
    7183.0, 8805.0, 8927.0, 8948.0, 12183.0, 12185.0, 12723.0, 12842.0,
];

/// Table 6 "rigid shaft": first ten natural frequencies (Hz).
pub const TABLE6_RIGID_HZ: [f64; 10] = [
    659.0, 1852.0, 3000.0, 3431.0, 3764.0, 3773.0, 4309.0, 4933.0, 9333.0, 10250.0,
];

/// Section 7.2: first natural frequency at 0.25k and 0.5k shaft stiffness (Hz).
pub const FIRST_FREQUENCY_AT_025K_HZ: f64 = 64.19;
/// Section 7.2: first natural frequency at 0.5k (Hz).
pub const FIRST_FREQUENCY_AT_05K_HZ: f64 = 90.68;

/// Section 5.1: maximum static deformation per shaft (m) and its global 1-based node.
pub const STATIC_MAXIMA: [(&str, f64, usize); 3] = [
    ("input", 0.55e-6, 7),
    ("intermediate", 1.98e-6, 20),
    ("output", 1.70e-6, 29),
];

/// MODEL.md section 1: static mesh forces at 100 N m output torque (N), T / r_b.
pub const STATIC_MESH_FORCES_N: [f64; 2] = [457.2, 1418.9];

/// Table 5: "mean bearing radial loads" (N), per shaft (near input, near output). They do
/// not balance the mesh forces (MODEL.md section 7), so they are shown, never matched.
pub const TABLE5_BEARING_LOADS_N: [[f64; 2]; 3] =
    [[112.29, 42.10], [-28.36, 189.16], [-85.91, -233.25]];
