//! The chain form of a unit band factor whose rows have one neighbour each (the paper shaft
//! element couples only v-v, w-w and theta-theta of adjacent nodes): the triangular solves as
//! interleaved two-term recurrences whose running values stay in registers.

use super::PAD;

/// Lu as chains: every row has at most one parent (off-diagonal entry of its row of Lu) and
/// at most one child (of its row of Lu^T). The rows are cut into segments over which the
/// parent (resp. child) offset is one constant o <= [`MAX_CHAIN_OFFSET`] (rows without a
/// parent join any segment with a zero coefficient); within a segment the recurrence
/// `z_i = x_i - l_i z_{i - o}` runs as o interleaved chains whose last values stay in
/// registers, blocks of o rows at a time.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Chains {
    /// Lu[i, parent(i)] (0 without a parent) and Lu[child(i), i] (0 without a child).
    l: Vec<f64>,
    u: Vec<f64>,
    /// (first row, end row, offset), ascending rows.
    fwd: Vec<(usize, usize, usize)>,
    bwd: Vec<(usize, usize, usize)>,
}

/// Largest offset of the register chains (the paper element needs 3, 2 at a held end).
const MAX_CHAIN_OFFSET: usize = 6;

impl Chains {
    /// From the factor rows (`lower`/`upper`: n rows of nk entries, offsets descending).
    pub(super) fn of(n: usize, offsets: &[usize], lower: &[f64], upper: &[f64]) -> Option<Chains> {
        let nk = offsets.len();
        if nk == 0 {
            return None;
        }
        let desc: Vec<usize> = offsets.iter().rev().copied().collect();
        // per row: the one nonzero (offset, value), None without, Err with two or more
        let single = |rows: &[f64]| -> Option<Vec<Option<(usize, f64)>>> {
            let mut out = Vec::with_capacity(n);
            for row in rows.chunks_exact(nk) {
                let mut it = row
                    .iter()
                    .zip(&desc)
                    .filter(|(v, _)| **v != 0.0)
                    .map(|(&v, &o)| (o, v));
                let first = it.next();
                if it.next().is_some() {
                    return None;
                }
                out.push(first);
            }
            Some(out)
        };
        let segments = |rows: &[Option<(usize, f64)>]| -> Option<Vec<(usize, usize, usize)>> {
            let mut segs: Vec<(usize, usize, usize)> = Vec::new();
            let mut start = 0;
            let mut cur: Option<usize> = None;
            for (i, r) in rows.iter().enumerate() {
                match (r, cur) {
                    (None, _) => {}
                    (Some((o, _)), None) => cur = Some(*o),
                    (Some((o, _)), Some(c)) if *o == c => {}
                    (Some((o, _)), Some(c)) => {
                        segs.push((start, i, c));
                        start = i;
                        cur = Some(*o);
                    }
                }
            }
            segs.push((start, n, cur.unwrap_or(1)));
            segs.iter()
                .all(|&(_, _, o)| o <= MAX_CHAIN_OFFSET)
                .then_some(segs)
        };
        let lo = single(lower)?;
        let up = single(upper)?;
        Some(Chains {
            l: lo.iter().map(|r| r.map_or(0.0, |(_, v)| v)).collect(),
            u: up.iter().map(|r| r.map_or(0.0, |(_, v)| v)).collect(),
            fwd: segments(&lo)?,
            bwd: segments(&up)?,
        })
    }

    /// Lu z = x in place (padded x).
    #[inline(always)]
    pub(super) fn forward(&self, x: &mut [f64]) {
        for &(s, e, o) in &self.fwd {
            match o {
                1 => fwd_segment::<1>(x, &self.l, s, e),
                2 => fwd_segment::<2>(x, &self.l, s, e),
                3 => fwd_segment::<3>(x, &self.l, s, e),
                4 => fwd_segment::<4>(x, &self.l, s, e),
                5 => fwd_segment::<5>(x, &self.l, s, e),
                _ => fwd_segment::<6>(x, &self.l, s, e),
            }
        }
    }

    /// Lu^T x = w in place (padded x), segments from the last.
    #[inline(always)]
    pub(super) fn backward(&self, x: &mut [f64]) {
        for &(s, e, o) in self.bwd.iter().rev() {
            match o {
                1 => bwd_segment::<1>(x, &self.u, s, e),
                2 => bwd_segment::<2>(x, &self.u, s, e),
                3 => bwd_segment::<3>(x, &self.u, s, e),
                4 => bwd_segment::<4>(x, &self.u, s, e),
                5 => bwd_segment::<5>(x, &self.u, s, e),
                _ => bwd_segment::<6>(x, &self.u, s, e),
            }
        }
    }
}

/// Rows s..e of `z_i = x_i - l_i z_{i - O}` (padded x; rows before s are final).
#[inline(always)]
fn fwd_segment<const O: usize>(x: &mut [f64], l: &[f64], s: usize, e: usize) {
    // the O rows before s (padding zeros above the matrix)
    let mut p: [f64; O] = x[PAD + s - O..PAD + s].try_into().expect("O rows");
    let xs = &mut x[PAD + s..PAD + e];
    let ls = &l[s..e];
    let mut xb = xs.chunks_exact_mut(O);
    let mut lb = ls.chunks_exact(O);
    for (xc, lc) in (&mut xb).zip(&mut lb) {
        let xc: &mut [f64; O] = xc.try_into().expect("chunk of O");
        let lc: &[f64; O] = lc.try_into().expect("chunk of O");
        for j in 0..O {
            let z = xc[j] - lc[j] * p[j];
            xc[j] = z;
            p[j] = z;
        }
    }
    for ((xi, li), pj) in xb.into_remainder().iter_mut().zip(lb.remainder()).zip(&p) {
        *xi -= li * pj;
    }
}

/// Rows e-1 down to s of `x_i = w_i - u_i x_{i + O}` (padded x; rows from e on are final).
#[inline(always)]
fn bwd_segment<const O: usize>(x: &mut [f64], u: &[f64], s: usize, e: usize) {
    // the O rows from e (padding zeros past the matrix)
    let mut p: [f64; O] = x[PAD + e..PAD + e + O].try_into().expect("O rows");
    let rem = (e - s) % O;
    let xs = &mut x[PAD + s..PAD + e];
    let us = &u[s..e];
    let mut xb = xs.rchunks_exact_mut(O);
    let mut ub = us.rchunks_exact(O);
    for (xc, uc) in (&mut xb).zip(&mut ub) {
        let xc: &mut [f64; O] = xc.try_into().expect("chunk of O");
        let uc: &[f64; O] = uc.try_into().expect("chunk of O");
        for j in 0..O {
            let z = xc[j] - uc[j] * p[j];
            xc[j] = z;
            p[j] = z;
        }
    }
    // the first rem rows: row s + i continues the chain at position i + O - rem
    for ((xi, ui), pj) in xb
        .into_remainder()
        .iter_mut()
        .zip(ub.remainder())
        .zip(&p[O - rem..])
    {
        *xi -= ui * pj;
    }
}
