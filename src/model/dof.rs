//! Degree-of-freedom map: which global equation each (node, DOF kind) is.

use super::system::Formulation;

/// The kinds of nodal DOF. Translations v, w (m) in the transverse plane; section rotations
/// phi_v, phi_w signed like dv/dx, dw/dx (rad, Timoshenko only); torsion theta (rad).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum DofKind {
    /// Transverse translation v (m).
    V,
    /// Transverse translation w (m).
    W,
    /// Section rotation in the v-plane, signed like dv/dx (rad).
    PhiV,
    /// Section rotation in the w-plane, signed like dw/dx (rad).
    PhiW,
    /// Torsional rotation theta (rad).
    Theta,
}

impl DofKind {
    /// The DOFs per node of a formulation, in their local order.
    pub fn per_node(f: Formulation) -> &'static [DofKind] {
        match f {
            Formulation::Paper => &[DofKind::V, DofKind::W, DofKind::Theta],
            Formulation::Timoshenko => &[
                DofKind::V,
                DofKind::W,
                DofKind::PhiV,
                DofKind::PhiW,
                DofKind::Theta,
            ],
        }
    }
}

/// Map from (global node, DOF kind) to the index in the full vector (all DOFs) and in the
/// reduced vector (constrained DOFs removed). Nodes are 0-based here; reports add 1.
#[derive(Debug, Clone)]
pub struct DofMap {
    kinds: &'static [DofKind],
    nodes: usize,
    /// full index -> reduced index (None when constrained)
    reduced_of_full: Vec<Option<usize>>,
    /// reduced index -> full index
    full_of_reduced: Vec<usize>,
}

impl DofMap {
    /// Builds the map for `nodes` nodes of formulation `f`, with `constrained` full indices held.
    pub fn new(f: Formulation, nodes: usize, constrained: &[usize]) -> Self {
        let kinds = DofKind::per_node(f);
        let n_full = nodes * kinds.len();
        let mut reduced_of_full = vec![None; n_full];
        let mut full_of_reduced = Vec::with_capacity(n_full);
        for (i, slot) in reduced_of_full.iter_mut().enumerate() {
            if !constrained.contains(&i) {
                *slot = Some(full_of_reduced.len());
                full_of_reduced.push(i);
            }
        }
        DofMap {
            kinds,
            nodes,
            reduced_of_full,
            full_of_reduced,
        }
    }
    /// DOFs per node.
    pub fn per_node(&self) -> usize {
        self.kinds.len()
    }
    /// The DOF kinds per node, in order.
    pub fn kinds(&self) -> &'static [DofKind] {
        self.kinds
    }
    /// Number of nodes.
    pub fn nodes(&self) -> usize {
        self.nodes
    }
    /// Size of the full vector.
    pub fn n_full(&self) -> usize {
        self.reduced_of_full.len()
    }
    /// Size of the reduced vector (the system's DOF count).
    pub fn n(&self) -> usize {
        self.full_of_reduced.len()
    }
    /// Full index of (node, kind), or None when the formulation lacks that kind.
    pub fn full(&self, node: usize, kind: DofKind) -> Option<usize> {
        let k = self.kinds.iter().position(|&x| x == kind)?;
        Some(node * self.kinds.len() + k)
    }
    /// Reduced index of (node, kind), or None when constrained or absent.
    pub fn reduced(&self, node: usize, kind: DofKind) -> Option<usize> {
        self.full(node, kind).and_then(|i| self.reduced_of_full[i])
    }
    /// Reduced index of a full index.
    pub fn reduced_of_full(&self, i: usize) -> Option<usize> {
        self.reduced_of_full[i]
    }
    /// Full index of a reduced index.
    pub fn full_of_reduced(&self, i: usize) -> usize {
        self.full_of_reduced[i]
    }
    /// (node, kind) of a full index.
    pub fn describe(&self, full: usize) -> (usize, DofKind) {
        (full / self.kinds.len(), self.kinds[full % self.kinds.len()])
    }
    /// Expands a reduced vector to the full one (zeros at constrained DOFs).
    pub fn expand(&self, reduced: &[f64]) -> Vec<f64> {
        let mut full = vec![0.0; self.n_full()];
        for (r, &f) in self.full_of_reduced.iter().enumerate() {
            full[f] = reduced[r];
        }
        full
    }
}
