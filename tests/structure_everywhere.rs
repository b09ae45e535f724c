//! The declared ModelStructure holds everywhere in the admissible region, not only at the
//! probe points: at 2000 random admissible points per differentiable model (parameters
//! anywhere in their declared ranges, flags either way, states and inputs scattered; another
//! seed than the probe's), every non-zero entry of the exact Jacobian (forward-mode dual
//! numbers) of the outputs and derivatives with respect to the states and inputs is declared.
//! The FMI 2 and FMI 3 XML are generated from this one structure (the drift test holds them).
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
        let mut points = admissible_points(info, model.as_ref(), &bases, 1000, 0xc0ffee);
        points.extend(admissible_points(info, model.as_ref(), &bases, 1000, 0xbeef));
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
                        *missing.entry((table[u].name, table[k].name)).or_insert(0usize) += 1;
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
