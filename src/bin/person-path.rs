//! `person-path`: plan the person's walk in a scene, as the PersonTarget FMU does, and write
//! the raw RRT-Connect path, the pruned one and the smoothed one (sampled every 5 cm) as CSV.
//!
//! ```text
//! person-path SCENE [--seed N] [--radius R] [--no-shortcut] [--no-smoothing] [--out FILE]
//! ```
//! SCENE is a bundled name (open, forest-sparse, forest-dense, corridor, city) or a file path.
//! Columns: `path,x,y` with path in raw, pruned, smoothed.

use std::fmt::Write as _;
use std::process::ExitCode;

use quadfmu::fmus::person_target::{PersonTarget, V, plan_walk};
use quadfmu::model::{Model, Store};
use quadfmu::scene::Scene;
use quadfmu::scene::generate::{self, BUNDLED};

fn run(args: &[String]) -> Result<(), String> {
    let name = args
        .first()
        .ok_or("usage: person-path SCENE [--seed N] [--radius R] [--no-shortcut] [--no-smoothing] [--out FILE]")?;
    let scene = if BUNDLED.contains(&name.as_str()) {
        generate::bundled(name)?
    } else {
        Scene::from_file(std::path::Path::new(name)).map_err(|e| e.to_string())?
    };
    let mut store = Store::from_table(&PersonTarget::variables());
    let mut out = None;
    let mut i = 1;
    while i < args.len() {
        let value = |k: usize| args.get(k).ok_or_else(|| format!("{} needs a value", args[i]));
        match args[i].as_str() {
            "--seed" => store.integers[V::seed.i()] = value(i + 1)?.parse().map_err(|_| "--seed: not an integer")?,
            "--radius" => {
                store.reals[V::person_radius.i()] = value(i + 1)?.parse().map_err(|_| "--radius: not a number")?
            }
            "--out" => out = Some(value(i + 1)?.clone()),
            "--no-shortcut" => {
                store.booleans[V::shortcut.i()] = false;
                i -= 1;
            }
            "--no-smoothing" => {
                store.booleans[V::smoothing.i()] = false;
                i -= 1;
            }
            other => return Err(format!("unknown option {other}")),
        }
        i += 2;
    }
    let plan = plan_walk(scene, &store).map_err(|e| e.to_string())?;
    let mut csv = String::from("path,x,y\n");
    let smoothed = plan.walk.path.sample(0.05);
    for (label, points) in [
        ("raw", &plan.route.raw),
        ("pruned", &plan.route.pruned),
        ("smoothed", &smoothed),
    ] {
        for p in points.iter() {
            let _ = writeln!(csv, "{label},{:.6},{:.6}", p[0], p[1]);
        }
    }
    match out {
        Some(path) => std::fs::write(&path, csv).map_err(|e| format!("{path}: {e}")),
        None => {
            print!("{csv}");
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("person-path: {message}");
            ExitCode::FAILURE
        }
    }
}
