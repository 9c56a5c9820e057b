//! Where a mesh stiffness curve jumps, and its mean over a window of mesh positions.
//!
//! The rectangular, potential-energy and table models jump when a tooth pair enters or
//! leaves contact, at mesh positions known in advance. A time step that samples k(s) only at
//! its end points is first-order wrong at every jump (the jump is felt a fraction of a step
//! early or late). The dynamics therefore use, at each step's end point, the mean of k over
//! the step's dual cell (half a step on either side, [`MeshStiffness::cell_mean`]): with the
//! trapezoidal force integral of the average-acceleration scheme, that places the jump's
//! impulse where it belongs to second order. The extremes of the mesh force inside a step
//! are evaluated at the jump itself ([`MeshStiffness::jump_in`]).

use super::mesh_stiffness::{floor_fast, MeshStiffness, MeshStiffnessModel};

/// Gauss-Legendre 2-point abscissae on [-1, 1] (exact for cubics on each smooth piece).
const GAUSS: [f64; 2] = [-0.577_350_269_189_625_8, 0.577_350_269_189_625_8];

impl MeshStiffness {
    /// Positions in [0, 1) where k(s) jumps (pairs entering or leaving contact), sorted; at
    /// most four. Empty for the constant model.
    pub fn jumps(&self) -> ([f64; 4], usize) {
        let mut out = [0.0; 4];
        let mut n = 0;
        let mut push = |x: f64| {
            let x = x - x.floor();
            if n < 4 && !out[..n].iter().any(|&y: &f64| (y - x).abs() < 1e-12) {
                out[n] = x;
                n += 1;
            }
        };
        match self {
            MeshStiffness::Constant(_) => {}
            // pairs enter and leave at the table's breaks, the same in every cycle
            MeshStiffness::Ltca(t) => {
                for &b in t.breaks() {
                    push(b);
                }
            }
            MeshStiffness::Rectangular(r) => {
                let e = r.contact_ratio();
                if e > 1.0 && e < 2.0 && r.k_double() != r.k_single() {
                    push(0.0);
                    push(e - 1.0);
                }
            }
            MeshStiffness::PotentialEnergy(p) => {
                let e = p.contact_ratio();
                push(0.0);
                if e.fract() != 0.0 {
                    push(e.fract());
                }
            }
            MeshStiffness::Table(t) => {
                let (s, k) = (t.positions(), t.values());
                for i in 1..s.len() {
                    if s[i] == s[i - 1] && k[i] != k[i - 1] {
                        push(s[i]);
                    }
                }
                // across the period boundary: the last point is the left limit at s = 1
                if let (Some(&sl), Some(&kl)) = (s.last(), k.last()) {
                    if sl == 1.0 && s[0] == 0.0 && kl != k[0] {
                        push(0.0);
                    }
                }
            }
        }
        out[..n].sort_by(f64::total_cmp);
        (out, n)
    }

    /// The first jump position in the half-open interval (a, b] of mesh positions (a <= b,
    /// not reduced), or None.
    pub fn jump_in(&self, a: f64, b: f64) -> Option<f64> {
        let (j, n) = self.jumps();
        first_jump_in(&j[..n], a, b)
    }

    /// Mean of k (N/m) over the mesh positions [a, b] (any order; equal ends give k(a)),
    /// split at the jumps and integrated by two-point Gauss on each smooth piece (exact for
    /// piecewise-linear curves). Allocation-free.
    pub fn window_mean(&self, a: f64, b: f64) -> f64 {
        let (j, n) = self.jumps();
        self.window_mean_among(&j[..n], a, b)
    }

    /// [`Self::window_mean`] with the jump positions of [`Self::jumps`] given (a caller that
    /// evaluates the mean every time step keeps them instead of finding them again).
    pub fn window_mean_among(&self, jumps: &[f64], a: f64, b: f64) -> f64 {
        self.window_mean_by(a, b, |lo, hi| first_jump_in(jumps, lo, hi))
    }

    /// [`Self::window_mean`] with the jump search given: `first_jump(lo, hi)` must answer
    /// what [`first_jump_in`] over the curve's jumps answers (e.g. [`JumpBound::first_jump_in`]).
    pub fn window_mean_by(
        &self,
        a: f64,
        b: f64,
        first_jump: impl FnMut(f64, f64) -> Option<f64>,
    ) -> f64 {
        // one loop per model, so that each point value is the model's own (inlined) one
        match self {
            MeshStiffness::Ltca(t) => t.window_mean(a, b),
            MeshStiffness::Constant(m) => m.stiffness_at(a),
            MeshStiffness::Rectangular(m) => window_mean_of(m, a, b, first_jump),
            MeshStiffness::PotentialEnergy(m) => window_mean_of(&**m, a, b, first_jump),
            MeshStiffness::Table(m) => window_mean_of(m, a, b, first_jump),
        }
    }

    /// Mean of k over the dual cell of a step end point at mesh position `s`: half the mesh
    /// advance `ds` of the step on either side (N/m).
    pub fn cell_mean(&self, s: f64, ds: f64) -> f64 {
        let (j, n) = self.jumps();
        self.cell_mean_among(&j[..n], s, ds)
    }

    /// [`Self::cell_mean`] with the jump positions given.
    pub fn cell_mean_among(&self, jumps: &[f64], s: f64, ds: f64) -> f64 {
        let h = 0.5 * ds.abs();
        self.window_mean_among(jumps, s - h, s + h)
    }
}

/// The first of the periodic jump positions `jumps` (in [0, 1), repeated every mesh cycle)
/// in the half-open interval (a, b] of mesh positions (a <= b, not reduced), or None.
pub fn first_jump_in(jumps: &[f64], a: f64, b: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    for &x in jumps {
        let p = jump_above(x, a);
        if p <= b && best.is_none_or(|q| p < q) {
            best = Some(p);
        }
    }
    best
}

/// The mean of `k` over [a, b] (any order; equal ends give k at the upper one), split at
/// the jumps `first_jump` finds and integrated by two-point Gauss on each smooth piece.
#[inline]
fn window_mean_of<M: MeshStiffnessModel>(
    k: &M,
    a: f64,
    b: f64,
    mut first_jump: impl FnMut(f64, f64) -> Option<f64>,
) -> f64 {
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    let w = b - a;
    if !(w > 0.0) {
        return k.stiffness_at(b);
    }
    let mut sum = 0.0;
    let mut lo = a;
    loop {
        let hi = match first_jump(lo, b) {
            Some(x) if x < b && x > lo => x,
            _ => b,
        };
        let (c, r) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        if r > 0.0 {
            sum += r * GAUSS.iter().map(|g| k.stiffness_at(c + g * r)).sum::<f64>();
        }
        if hi >= b {
            break;
        }
        lo = hi;
    }
    sum / w
}

/// Smallest of the positions [`first_jump_in`] would find above `a` for each jump (no upper
/// end), +inf without jumps (or for a NaN `a`).
pub fn next_jump_after(jumps: &[f64], a: f64) -> f64 {
    let mut next = f64::INFINITY;
    for &x in jumps {
        let p = jump_above(x, a);
        if p < next {
            next = p;
        }
    }
    next
}

/// The position `x + m` just above `a` of the periodic jump `x`, as [`first_jump_in`]
/// computes it.
#[inline(always)]
fn jump_above(x: f64, a: f64) -> f64 {
    // smallest x + m > a
    let m = floor_fast(a - x) + 1.0;
    let p = x + m;
    if p <= a {
        // a - x rounded just below a whole number
        p + 1.0
    } else {
        p
    }
}

/// [`first_jump_in`] with a remembered bound: a time step asks for the jumps of a window
/// that moves a little each step, and most windows hold none. The position
/// [`first_jump_in`] finds for a jump does not decrease as the lower end `a` grows (its
/// whole number m does not, and x + m is rounded once more, by an ulp, at most), so the
/// positions above any `a >= from` are at least [`next_jump_after`]`(from)` less a few ulps;
/// `below` is that less a margin far above the rounding. A window (a, b] with `a >= from`
/// and `b < below` holds no jump; any other is searched (and the bound moved to its `a`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JumpBound {
    from: f64,
    below: f64,
}

impl Default for JumpBound {
    /// No bound yet: the first window is searched.
    fn default() -> Self {
        JumpBound {
            from: f64::INFINITY,
            below: f64::NEG_INFINITY,
        }
    }
}

impl JumpBound {
    /// `first_jump_in(jumps, a, b)`, bit for bit; `jumps` must be the same every call.
    #[inline]
    pub fn first_jump_in(&mut self, jumps: &[f64], a: f64, b: f64) -> Option<f64> {
        if a >= self.from && b < self.below {
            return None;
        }
        let next = next_jump_after(jumps, a);
        self.from = a;
        self.below = if next.is_finite() {
            next - (next.abs() + 1.0) * 1e-12
        } else {
            next
        };
        first_jump_in(jumps, a, b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::excitation::{RectangularStiffness, TableStiffness};

    #[test]
    fn rectangular_jumps_and_window_means_are_exact() {
        let r = RectangularStiffness::from_values(1.6, 1e8, 2e8).unwrap();
        let k = MeshStiffness::Rectangular(r);
        let (j, n) = k.jumps();
        assert_eq!(n, 2);
        assert!((j[0] - 0.0).abs() < 1e-15 && (j[1] - 0.6).abs() < 1e-12);
        assert!((k.jump_in(0.5, 0.7).unwrap() - 0.6).abs() < 1e-12);
        assert!((k.jump_in(0.7, 1.2).unwrap() - 1.0).abs() < 1e-15);
        assert_eq!(k.jump_in(0.61, 0.99), None);
        // window [0.55, 0.65]: half double (2e8), half single (1e8)
        let m = k.window_mean(0.55, 0.65);
        assert!((m - 1.5e8).abs() < 1e-4, "{m}");
        // window over exactly one cycle = the mean
        let m = k.window_mean(0.3, 1.3);
        assert!((m - k.mean()).abs() < 1e-6 * k.mean(), "{m}");
        // zero width = point value
        assert_eq!(k.cell_mean(0.2, 0.0), 2e8);
        assert_eq!(k.cell_mean(0.7, 1e-3), 1e8);
    }

    #[test]
    fn jump_bound_answers_as_the_search() {
        let jumps = [0.0, 0.6];
        let mut bound = JumpBound::default();
        let mut skipped = 0;
        // windows moving forward (ends on the jumps too), then backward, then far out
        let starts = (0..4000)
            .map(|k| -2.0 + k as f64 * 0.00125)
            .chain((0..400).map(|k| 3.0 - k as f64 * 0.0031))
            .chain((0..400).map(|k| 1e6 + k as f64 * 0.0013));
        for a in starts {
            for b in [a, a + 0.0025, a + 0.6, a + 1.5] {
                let searched = first_jump_in(&jumps, a, b);
                let before = bound;
                assert_eq!(bound.first_jump_in(&jumps, a, b), searched, "({a}, {b}]");
                skipped += usize::from(bound == before);
            }
        }
        assert!(skipped > 8000, "the bound answered only {skipped} windows");
        // the cached search gives the same window means, bit for bit
        let r = RectangularStiffness::from_values(1.6, 1e8, 2e8).unwrap();
        let k = MeshStiffness::Rectangular(r);
        let (j, n) = k.jumps();
        let mut bound = JumpBound::default();
        for step in 0..3000 {
            let s = 0.3 + step as f64 * 0.0021;
            let exact = k.window_mean_among(&j[..n], s - 0.00105, s + 0.00105);
            let cached = k.window_mean_by(s - 0.00105, s + 0.00105, |lo, hi| {
                bound.first_jump_in(&j[..n], lo, hi)
            });
            assert_eq!(cached.to_bits(), exact.to_bits(), "{s}");
        }
    }

    #[test]
    fn table_window_mean_integrates_the_linear_pieces() {
        let t =
            TableStiffness::from_points(&[(0.0, 1e8), (0.5, 3e8), (0.5, 1e8), (1.0, 1e8)]).unwrap();
        let k = MeshStiffness::Table(t);
        let (j, n) = k.jumps();
        assert_eq!(n, 1);
        assert!((j[0] - 0.5).abs() < 1e-15);
        // over [0.25, 0.5]: linear from 2e8 to 3e8: mean 2.5e8
        let m = k.window_mean(0.25, 0.5);
        assert!((m - 2.5e8).abs() < 1e-3, "{m}");
        // over [0.4, 0.6]: half of the ramp 2.6e8..3e8 (mean 2.8e8), half 1e8
        let m = k.window_mean(0.4, 0.6);
        assert!((m - 1.9e8).abs() < 1e-3, "{m}");
    }
}
