//! Obstacle memory: the rays' world-frame hit points kept in a bounded window, so an obstacle
//! stays known after the rays have turned away from it (a 0.3 m pillar between two rays 45 deg
//! apart is seen only when its surface is 0.24 m away, less than the body radius; it must have
//! been seen earlier, on a ray, and remembered). Planar: obstacles are upright.
//!
//! Bound: at most [`MEMORY_CAPACITY`] points. A new hit closer than the merge radius to a
//! remembered point refreshes that point's time and is not kept (moving the point instead
//! would let a ray sliding along a surface drag the remembered sample away from the part of
//! the surface nearest the vehicle); otherwise it takes a free slot, or,
//! when the memory is full, the slot of the remembered point farthest from the vehicle (the
//! oldest on a tie). A point not seen again for `max_age` is dropped. All of it is discrete
//! state in the FMU's store, so it serializes and restores exactly.

/// How many points the memory holds.
pub const MEMORY_CAPACITY: usize = 128;

/// One remembered point: world x, y [m] and the time it was last seen [s].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Remembered {
    pub x: f64,
    pub y: f64,
    pub seen: f64,
}

/// The live remembered points as the evaluation reads them: from a [`Remembered`] array, or
/// borrowed from `x, y, seen` triples kept elsewhere (an FMU's store), three values a point.
#[derive(Clone, Copy, Debug)]
pub enum MemoryView<'a> {
    Remembered(&'a [Remembered]),
    Triples(&'a [f64]),
}

impl<'a> MemoryView<'a> {
    /// True when nothing is remembered.
    pub fn is_empty(&self) -> bool {
        match self {
            Self::Remembered(m) => m.is_empty(),
            Self::Triples(m) => m.len() < 3,
        }
    }

    /// The points' planar positions, in memory order.
    pub fn points(self) -> PlanarPoints<'a> {
        PlanarPoints { view: self, next: 0 }
    }
}

/// The iterator of [`MemoryView::points`].
#[derive(Clone, Debug)]
pub struct PlanarPoints<'a> {
    view: MemoryView<'a>,
    next: usize,
}

impl Iterator for PlanarPoints<'_> {
    type Item = [f64; 2];

    fn next(&mut self) -> Option<[f64; 2]> {
        let k = self.next;
        let point = match self.view {
            MemoryView::Remembered(m) => m.get(k).map(|m| [m.x, m.y]),
            MemoryView::Triples(m) => m.get(3 * k..3 * k + 3).map(|m| [m[0], m[1]]),
        };
        self.next += 1;
        point
    }
}

/// The memory's settings.
#[derive(Clone, Copy, Debug)]
pub struct MemoryParams {
    pub merge_radius: f64,
    pub max_age: f64,
}

/// Merges the detected points into `points` (its first `count` entries are live) at time
/// `now`, seen from `vehicle`; returns the new count.
pub fn remember(
    points: &mut [Remembered; MEMORY_CAPACITY],
    count: usize,
    hits: impl Iterator<Item = [f64; 2]>,
    vehicle: [f64; 2],
    now: f64,
    p: &MemoryParams,
) -> usize {
    let mut count = count.min(MEMORY_CAPACITY);
    // age-out first, keeping the order of the rest
    let mut kept = 0;
    for k in 0..count {
        if now - points[k].seen <= p.max_age {
            points[kept] = points[k];
            kept += 1;
        }
    }
    count = kept;
    for hit in hits {
        let new = Remembered {
            x: hit[0],
            y: hit[1],
            seen: now,
        };
        let merge2 = p.merge_radius * p.merge_radius;
        let near = points[..count]
            .iter()
            .position(|m| (m.x - hit[0]).powi(2) + (m.y - hit[1]).powi(2) < merge2);
        if let Some(k) = near {
            points[k].seen = now;
        } else if count < MEMORY_CAPACITY {
            points[count] = new;
            count += 1;
        } else {
            let distance = |m: &Remembered| (m.x - vehicle[0]).powi(2) + (m.y - vehicle[1]).powi(2);
            let farthest = (0..count).fold(0, |best, k| {
                let (a, b) = (distance(&points[k]), distance(&points[best]));
                if a > b || (a == b && points[k].seen < points[best].seen) {
                    k
                } else {
                    best
                }
            });
            if distance(&new) <= distance(&points[farthest]) {
                points[farthest] = new;
            }
        }
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: MemoryParams = MemoryParams {
        merge_radius: 0.1,
        max_age: 10.0,
    };

    fn empty() -> [Remembered; MEMORY_CAPACITY] {
        [Remembered {
            x: 0.0,
            y: 0.0,
            seen: 0.0,
        }; MEMORY_CAPACITY]
    }

    #[test]
    fn merges_nearby_hits_and_ages_out() {
        let mut m = empty();
        let n = remember(
            &mut m,
            0,
            [[1.0, 0.0], [1.05, 0.0], [2.0, 0.0]].into_iter(),
            [0.0; 2],
            0.0,
            &P,
        );
        assert_eq!(n, 2);
        assert_eq!((m[0].x, m[1].x), (1.0, 2.0));
        let n = remember(&mut m, n, [[2.02, 0.0]].into_iter(), [0.0; 2], 5.0, &P);
        assert_eq!(n, 2);
        // 11 s later the point seen at 0 s is gone, the one seen again at 5 s stays
        let n = remember(&mut m, n, std::iter::empty(), [0.0; 2], 11.0, &P);
        assert_eq!((n, m[0].x, m[0].seen), (1, 2.0, 5.0));
    }

    #[test]
    fn when_full_the_farthest_point_makes_room() {
        let mut m = empty();
        let far: Vec<_> = (0..MEMORY_CAPACITY).map(|k| [10.0 + k as f64, 0.0]).collect();
        let n = remember(&mut m, 0, far.into_iter(), [0.0; 2], 0.0, &P);
        assert_eq!(n, MEMORY_CAPACITY);
        let n = remember(&mut m, n, [[0.5, 0.5]].into_iter(), [0.0; 2], 1.0, &P);
        assert_eq!(n, MEMORY_CAPACITY);
        assert!(m.iter().any(|p| p.x == 0.5) && !m.iter().any(|p| p.x == 10.0 + (MEMORY_CAPACITY - 1) as f64));
        // a hit farther than everything remembered is not taken
        let n = remember(&mut m, n, [[500.0, 0.0]].into_iter(), [0.0; 2], 1.0, &P);
        assert!(n == MEMORY_CAPACITY && !m.iter().any(|p| p.x == 500.0));
    }
}
