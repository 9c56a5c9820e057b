//! Placement of marker labels so that none overlaps another: each label goes into the first
//! lane (row or column) where it is clear of the labels already placed there; a label that
//! fits in no lane is left out (its marker line is still drawn).

/// One label to place: its position along the axis it marks and its extent along that axis
/// (px).
#[derive(Debug, Clone, Copy)]
pub struct Slot {
    /// Start of the label along the axis (px).
    pub start: f64,
    /// Length of the label along the axis (px).
    pub length: f64,
}

/// Assigns each slot, in the given order (most important first), the first of `lanes` lanes
/// where it keeps `gap` px from every slot already in that lane; `None` where no lane has room.
pub fn assign_lanes(slots: &[Slot], lanes: usize, gap: f64) -> Vec<Option<usize>> {
    let mut taken: Vec<Vec<(f64, f64)>> = vec![Vec::new(); lanes];
    slots
        .iter()
        .map(|s| {
            let (a, b) = (s.start, s.start + s.length);
            let lane = (0..lanes)
                .find(|&l| taken[l].iter().all(|&(c, d)| b + gap <= c || a >= d + gap))?;
            taken[lane].push((a, b));
            Some(lane)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::{assign_lanes, Slot};

    #[test]
    fn overlapping_labels_go_to_other_lanes_or_are_dropped() {
        let s = |start| Slot {
            start,
            length: 30.0,
        };
        // three labels on top of each other, one clear of them
        let lanes = assign_lanes(&[s(0.0), s(10.0), s(20.0), s(100.0)], 2, 2.0);
        assert_eq!(lanes, vec![Some(0), Some(1), None, Some(0)]);
    }
}
