//! The person's trail: breadcrumbs of the positions the person walked, and the setpoint
//! `follow_dist` of path length behind the person along them. Unlike seed 000's rigid point
//! behind the person along the heading ([`super::setpoint::virtual_setpoint`]), it never cuts a
//! corner the person walked round.
//!
//! Bound: a ring of [`TRAIL_CAPACITY`] crumbs at least `spacing` apart (so it covers at least
//! (capacity - 1) spacing of path); a crumb is laid when the person is `spacing` from the
//! newest one. Discrete state in the FMU's store, so it serializes and restores exactly.

use crate::model::Real;

/// How many crumbs the trail holds.
pub const TRAIL_CAPACITY: usize = 128;

/// The trail's crumbs, newest first: `crumb(k)` for k < `count`.
#[derive(Clone, Copy, Debug)]
pub struct Trail<'a> {
    /// The ring's [`TRAIL_CAPACITY`] slots, x and y interleaved (slot i at 2 i, 2 i + 1).
    pub slots: &'a [f64],
    /// Slot of the newest crumb.
    pub head: usize,
    pub count: usize,
}

impl Trail<'_> {
    /// The k-th newest crumb.
    pub fn crumb(&self, k: usize) -> [f64; 2] {
        let i = 2 * ((self.head + TRAIL_CAPACITY - k % TRAIL_CAPACITY) % TRAIL_CAPACITY);
        [self.slots[i], self.slots[i + 1]]
    }

    /// The live crumb count (a restored count beyond the capacity reads as full).
    pub fn len(&self) -> usize {
        self.count.min(TRAIL_CAPACITY)
    }

    /// True when no crumb is laid.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Where the trail setpoint lies: the point, the unit direction the person walked there, the
/// direction of the newest laid segment (from the second newest crumb to the newest: where the
/// trail grows, so the setpoint advances at the rate the person walks along it; the partial
/// segment to the person is left out, its direction is undefined while the person stands on a
/// crumb), and the number of crumbs newer than it (the segment it lies on ends at crumb
/// `newer`).
#[derive(Clone, Copy, Debug)]
pub struct TrailPoint<T> {
    pub point: [T; 2],
    pub direction: [T; 2],
    pub newest_direction: [T; 2],
    pub newer: usize,
}

/// The point `distance` of path length behind `person` along the trail (person, newest crumb,
/// older crumbs). Past the oldest crumb it is the oldest crumb. `heading` is the direction
/// when no segment has a length (the person stands on the only crumb).
pub fn point_behind<T: Real>(trail: &Trail, person: [T; 2], distance: T, heading: [T; 2]) -> TrailPoint<T> {
    let mut remaining = distance;
    let mut newer = person;
    let mut direction = heading;
    let newest_direction = (trail.len() >= 2)
        .then(|| {
            let (a, b) = (trail.crumb(0), trail.crumb(1));
            let length = (a[0] - b[0]).hypot(a[1] - b[1]);
            (length > 1e-9).then(|| [T::from((a[0] - b[0]) / length), T::from((a[1] - b[1]) / length)])
        })
        .flatten()
        .unwrap_or(heading);
    for k in 0..trail.len() {
        let c = trail.crumb(k);
        let older = [T::from(c[0]), T::from(c[1])];
        let seg = [newer[0] - older[0], newer[1] - older[1]];
        let length = (seg[0] * seg[0] + seg[1] * seg[1]).sqrt();
        if length > T::from(1e-9) {
            direction = [seg[0] / length, seg[1] / length];
            if length >= remaining {
                return TrailPoint {
                    point: [newer[0] - direction[0] * remaining, newer[1] - direction[1] * remaining],
                    direction,
                    newest_direction,
                    newer: k,
                };
            }
            remaining -= length;
        }
        newer = older;
    }
    TrailPoint {
        point: newer,
        direction,
        newest_direction,
        newer: trail.len(),
    }
}

/// Lays a crumb at `person` when it is `spacing` from the newest one (or the trail is empty);
/// returns the new (head, count).
pub fn extend(
    slots: &mut [[f64; 2]; TRAIL_CAPACITY],
    head: usize,
    count: usize,
    person: [f64; 2],
    spacing: f64,
) -> (usize, usize) {
    let count = count.min(TRAIL_CAPACITY);
    let head = head % TRAIL_CAPACITY;
    if count > 0 {
        let newest = slots[head];
        if (person[0] - newest[0]).hypot(person[1] - newest[1]) < spacing {
            return (head, count);
        }
    }
    let next = if count == 0 { head } else { (head + 1) % TRAIL_CAPACITY };
    slots[next] = person;
    (next, (count + 1).min(TRAIL_CAPACITY))
}

/// A straight trail behind a person at `person` facing `yaw`, long enough for `distance`
/// (seed 000's geometry at the start, when nobody has walked yet); returns (head, count).
pub fn straight(
    slots: &mut [[f64; 2]; TRAIL_CAPACITY],
    person: [f64; 2],
    yaw: f64,
    distance: f64,
    spacing: f64,
) -> (usize, usize) {
    let n = ((distance / spacing).ceil() as usize + 2).min(TRAIL_CAPACITY);
    for (j, slot) in slots.iter_mut().take(n).enumerate() {
        let back = (n - 1 - j) as f64 * spacing;
        *slot = [person[0] - back * yaw.cos(), person[1] - back * yaw.sin()];
    }
    (n - 1, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_setpoint_follows_the_corner_the_person_walked() {
        let mut slots = [[0.0; 2]; TRAIL_CAPACITY];
        // walked east to (0, 0), then north to (0, 0.5): 1.2 m back is 0.7 m west of the corner
        let (mut head, mut count) = straight(&mut slots, [0.0, 0.0], 0.0, 2.0, 0.1);
        for k in 1..=5 {
            (head, count) = extend(&mut slots, head, count, [0.0, k as f64 * 0.1], 0.1);
        }
        let trail = Trail {
            slots: slots.as_flattened(),
            head,
            count,
        };
        let at = point_behind::<f64>(&trail, [0.0, 0.5], 1.2, [0.0, 1.0]);
        assert!((at.point[0] + 0.7).abs() < 1e-9 && at.point[1].abs() < 1e-9, "{at:?}");
        assert!((at.direction[0] - 1.0).abs() < 1e-12);
        // the setpoint advances at the rate the newest (northbound) segment grows
        assert!(at.newest_direction[0].abs() < 1e-12 && (at.newest_direction[1] - 1.0).abs() < 1e-12);
        // the rigid point behind the person would be (0, -0.7), through the corner's wall
        // a person between crumbs: the newest segment is partial
        let at = point_behind::<f64>(&trail, [0.0, 0.55], 0.05, [0.0, 1.0]);
        assert!(at.point[0].abs() < 1e-12 && (at.point[1] - 0.5).abs() < 1e-12 && at.newer == 0);
    }

    #[test]
    fn the_ring_keeps_the_newest_crumbs() {
        let mut slots = [[0.0; 2]; TRAIL_CAPACITY];
        let (mut head, mut count) = (0, 0);
        for k in 0..300 {
            (head, count) = extend(&mut slots, head, count, [k as f64 * 0.1, 0.0], 0.1 - 1e-9);
        }
        let trail = Trail {
            slots: slots.as_flattened(),
            head,
            count,
        };
        assert_eq!(trail.len(), TRAIL_CAPACITY);
        assert!((trail.crumb(0)[0] - 29.9).abs() < 1e-9 && (trail.crumb(TRAIL_CAPACITY - 1)[0] - 17.2).abs() < 1e-9);
        // past the oldest crumb the setpoint stops there
        let at = point_behind::<f64>(&trail, [30.0, 0.0], 100.0, [1.0, 0.0]);
        assert_eq!(at.newer, TRAIL_CAPACITY);
        assert!((at.point[0] - 17.2).abs() < 1e-9);
    }
}
