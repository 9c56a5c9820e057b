//! Time-varying excitation: mesh stiffness, transmission error, bearing stiffness (placeholder).
