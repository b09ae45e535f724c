//! The declared ModelStructure holds everywhere in the admissible region, not only at the
//! probe points: at 2000 random admissible points per differentiable model (parameters
//! anywhere in their declared ranges, flags either way, states and inputs scattered; another
//! seed than the probe's), every non-zero entry of the exact Jacobian (forward-mode dual
//! numbers) of the outputs and derivatives with respect to the states and inputs is declared.
//! The FMI 2 and FMI 3 XML are generated from this one structure (the drift test holds them).
//! The models without derivatives (ray casts, sample-and-hold) are checked the same way by
//! perturbation: at 1000 random admissible points, no output changes when an input it is not
//! declared to depend on moves, by any of three step sizes.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use num_dual::Dual64;
use quadfmu::model::admissible::admissible_points;
use quadfmu::model::{Causality, Kind};

#[test]
fn no_jacobian_entry_is_undeclared_at_random_admissible_points() {
    for info in quadfmu::fmus::registry().iter().filter(|m| m.differentiable) {
        let model = info.new_model();
        let structure = info.structure();
        let table = &info.variables;
        let n = table.len();
        let mut declared = vec![vec![false; n]; n];
        for d in structure.outputs.iter().chain(&structure.derivatives) {
            for &k in &d.knowns {
                declared[d.unknown][k] = true;
            }
        }
        let unknowns: Vec<usize> = structure
            .outputs
            .iter()
            .chain(&structure.derivatives)
            .map(|d| d.unknown)
            .collect();
        let knowns: Vec<usize> = (0..n)
            .filter(|&k| {
                matches!(table[k].kind, Kind::Real { .. })
                    && (table[k].causality == Causality::Input || info.states.iter().any(|&(s, _)| s == k))
            })
            .collect();
        let bases = info.probe_bases();
        let mut points = admissible_points(&info.probe_spec(), model.as_ref(), &bases, 1000, 0xc0ffee);
        points.extend(admissible_points(
            &info.probe_spec(),
            model.as_ref(),
            &bases,
            1000,
            0xbeef,
        ));
        assert!(
            points.len() >= 1800,
            "{}: {} admissible points",
            info.identifier,
            points.len()
        );
        let mut missing = std::collections::BTreeMap::new();
        for point in &points {
            for &k in &knowns {
                let mut duals: Vec<Dual64> = point.reals.iter().map(|&x| Dual64::from(x)).collect();
                duals[k].eps = 1.0;
                model.equations_dual(point, &mut duals);
                for &u in &unknowns {
                    if duals[u].eps != 0.0 && duals[u].eps.is_finite() && !declared[u][k] {
                        *missing
                            .entry((table[u].name.clone(), table[k].name.clone()))
                            .or_insert(0usize) += 1;
                    }
                }
            }
        }
        println!(
            "{}: {} points, {} undeclared entries",
            info.identifier,
            points.len(),
            missing.len()
        );
        for ((u, k), count) in missing.iter().take(20) {
            println!("  d {u} / d {k} non-zero at {count} points");
        }
        assert!(
            missing.is_empty(),
            "{}: {} undeclared Jacobian entries",
            info.identifier,
            missing.len()
        );
    }
}

#[test]
fn no_output_moves_with_an_undeclared_input_of_a_model_without_derivatives() {
    let mut checked = 0;
    for info in quadfmu::fmus::registry()
        .iter()
        .filter(|m| !m.differentiable && !m.inputs.is_empty())
    {
        let model = info.probe_model();
        let structure = info.structure();
        let table = &info.variables;
        let mut points = admissible_points(&info.probe_spec(), model.as_ref(), &info.probe_bases(), 1000, 0xfeed);
        assert!(
            points.len() >= 900,
            "{}: {} admissible points",
            info.identifier,
            points.len()
        );
        let mut missing = std::collections::BTreeMap::new();
        let mut moved_declared = 0usize;
        for point in &mut points {
            let mut base = point.clone();
            info.evaluate(model.as_ref(), &mut base);
            for &k in &info.inputs {
                if !matches!(table[k].kind, Kind::Real { .. }) {
                    continue;
                }
                for relative in [1e-6, 1e-3, 1e-1] {
                    let mut moved = point.clone();
                    moved.reals[k] += relative * point.reals[k].abs().max(1.0);
                    info.evaluate(model.as_ref(), &mut moved);
                    for d in &structure.outputs {
                        let u = d.unknown;
                        let changed = base.reals[u].to_bits() != moved.reals[u].to_bits()
                            || base.booleans[u] != moved.booleans[u]
                            || base.integers[u] != moved.integers[u];
                        if changed && !d.knowns.contains(&k) {
                            *missing
                                .entry((table[u].name.clone(), table[k].name.clone()))
                                .or_insert(0usize) += 1;
                        }
                        moved_declared += usize::from(changed && d.knowns.contains(&k));
                    }
                }
            }
        }
        println!(
            "{}: {} points, {moved_declared} output moves (all declared), {} undeclared entries",
            info.identifier,
            points.len(),
            missing.len()
        );
        // the perturbations reach the outputs, so the check has something to check; only a
        // Co-Simulation-only model that declares no output on an input may show no move
        // (PersonFollowing: its evaluation computes nothing, its inputs act through its steps,
        // tested in tests/person_following_wrench.rs)
        let declares_feedthrough = structure
            .outputs
            .iter()
            .any(|d| d.knowns.iter().any(|k| info.inputs.contains(k)));
        let step_only = !info.model_exchange && !declares_feedthrough;
        assert!(
            moved_declared > 1000 || (step_only && missing.is_empty()),
            "{}: only {moved_declared} output moves",
            info.identifier
        );
        for ((u, k), count) in missing.iter().take(20) {
            println!("  {u} moves with {k} at {count} perturbations");
        }
        assert!(
            missing.is_empty(),
            "{}: {} undeclared dependencies",
            info.identifier,
            missing.len()
        );
        checked += 1;
    }
    assert!(checked >= 1, "no model without derivatives has inputs");
}
