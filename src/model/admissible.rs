//! Random admissible operating points: every parameter with an exact start anywhere in its
//! declared range (log-uniform over wide positive ranges), flags either way, and the states
//! and inputs scattered around a base point. A point is admissible when the model's
//! cross-parameter checks accept it and its evaluation is finite. The structure probe takes
//! its union over such points, and the tests check the declared structure against the
//! Jacobian at other ones.

use super::erased::DynModel;
use super::store::Store;
use super::structure::ProbeSpec;
use super::variables::{Causality, Initial, Kind};
use crate::math::rng::SplitMix64;

/// A value of a parameter declared in [min, max] (either side may be open).
fn in_range(rng: &mut SplitMix64, start: f64, min: Option<f64>, max: Option<f64>) -> f64 {
    let scale = start.abs().max(1.0);
    let low = min.unwrap_or(start - 10.0 * scale);
    let high = max.unwrap_or(start + 10.0 * scale);
    if low >= 0.0 && high > 100.0 * low.max(1e-300) {
        // a random decade, then uniform in it: only + and *, so the points (and the probed
        // structure) are the same bits with any libm
        let mut base = low.max(high * 1e-9);
        let mut decades = 0u32;
        let mut top = base;
        while top * 10.0 <= high {
            top *= 10.0;
            decades += 1;
        }
        let pick = (rng.uniform(0.0, f64::from(decades) + 1.0) as u32).min(decades);
        for _ in 0..pick {
            base *= 10.0;
        }
        (base * rng.uniform(1.0, 10.0)).clamp(low, high)
    } else {
        rng.uniform(low, high)
    }
}

/// A random point around `base`: parameters (with probability 1/2 each) anywhere in their
/// ranges, flags flipped with probability 1/2, states and inputs moved by up to half their
/// size (at least 0.5).
pub fn random_point(info: &ProbeSpec, base: &Store, rng: &mut SplitMix64) -> Store {
    let mut point = base.clone();
    let is_state: Vec<bool> = (0..info.variables.len())
        .map(|i| info.states.iter().any(|&(s, _)| s == i))
        .collect();
    for (i, v) in info.variables.iter().enumerate() {
        let parameter = v.causality == Causality::Parameter && v.initial == Some(Initial::Exact);
        let moving = is_state[i] || v.causality == Causality::Input;
        match &v.kind {
            Kind::Real { min, max, .. } if parameter && rng.uniform(0.0, 1.0) < 0.5 => {
                point.reals[i] = in_range(rng, base.reals[i], *min, *max);
            }
            Kind::Real { min, max, .. } if moving => {
                let x = base.reals[i];
                let spread = 0.5 * x.abs().max(1.0);
                let lo = min.map_or(x - spread, |m| m.max(x - spread));
                let hi = max.map_or(x + spread, |m| m.min(x + spread));
                point.reals[i] = rng.uniform(lo, hi.max(lo));
            }
            Kind::Boolean { .. } if (parameter || v.causality == Causality::Input) && rng.uniform(0.0, 1.0) < 0.5 => {
                point.booleans[i] = !point.booleans[i];
            }
            _ => {}
        }
    }
    point
}

/// True when the model accepts the point's parameters and evaluates it to finite values.
pub fn admissible(model: &dyn DynModel, point: &Store) -> bool {
    if model.check_parameters(point).is_err() {
        return false;
    }
    let mut evaluated = point.clone();
    model.evaluate(&mut evaluated);
    evaluated.reals.iter().all(|x| x.is_finite())
}

/// `count` admissible random points around the bases (tried in turn), from `seed`; at most
/// 20 tries per point.
pub fn admissible_points(
    info: &ProbeSpec,
    model: &dyn DynModel,
    bases: &[Store],
    count: usize,
    seed: u64,
) -> Vec<Store> {
    let mut rng = SplitMix64::new(seed);
    let mut points = Vec::with_capacity(count);
    for k in 0..count * 20 {
        if points.len() == count || bases.is_empty() {
            break;
        }
        let point = random_point(info, &bases[k % bases.len()], &mut rng);
        if admissible(model, &point) {
            points.push(point);
        }
    }
    points
}
