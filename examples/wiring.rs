//! Runs a wiring file through the composite engine alone (no FMU around it), with a
//! PersonFollowing store's parameters as the host values, and prints the position of every
//! Quadrotor unit every 5 steps as CSV, each value as the hex bits of its f64 (so a reader can
//! compare bit for bit): `cargo run --release --example wiring -- wiring/two_drones.json
//! [scene] [seconds]`. Each step is one wiring step from t = k * step, as the Python master
//! (`quadfmu.sim.cosim`) steps; `py-tests/test_wiring.py` compares the two.

use std::process::ExitCode;

use quadfmu::fmus::by_identifier;
use quadfmu::fmus::person_following::build_loop;
use quadfmu::model::Context;
use quadfmu::model::composite::Tap;

fn run(args: &[String]) -> Result<String, String> {
    let path = args.first().ok_or("usage: wiring FILE [scene] [seconds]")?;
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let host = by_identifier("PersonFollowing").ok_or("no PersonFollowing model")?;
    let mut store = host.defaults();
    if let Some(scene) = args.get(1) {
        let index = host
            .variables
            .iter()
            .position(|v| v.name == "scene")
            .ok_or("no scene parameter")?;
        store.set_string(index, scene.clone());
    }
    let seconds: f64 = match args.get(2) {
        Some(s) => s.parse().map_err(|e| format!("seconds = {s}: {e}"))?,
        None => 4.0,
    };
    let context = Context {
        resources: Some(env!("CARGO_MANIFEST_DIR").into()),
        co_simulation: true,
    };
    let mut the_loop = build_loop(&text, &store, &context).map_err(|e| e.to_string())?;
    let wiring = the_loop.wiring().clone();
    let drones: Vec<&str> = (0..wiring.units.len())
        .filter(|&u| wiring.units[u].identifier == "Quadrotor")
        .map(|u| wiring.names[u].as_str())
        .collect();
    let mut taps = Vec::new();
    for name in &drones {
        taps.extend(Tap::resolve_all(&wiring, name, ["x", "y", "z"]).map_err(|e| e.to_string())?);
    }
    let columns: Vec<String> = drones
        .iter()
        .flat_map(|d| ["x", "y", "z"].map(|a| format!("{d}.{a}")))
        .collect();
    let mut out = format!("time,{}\n", columns.join(","));
    let row = |out: &mut String, time: f64, l: &quadfmu::model::composite::Loop| {
        let bits: Vec<String> = taps.iter().map(|t| format!("{:016x}", t.real(l).to_bits())).collect();
        out.push_str(&format!("{time},{}\n", bits.join(",")));
    };
    row(&mut out, 0.0, &the_loop);
    let step = wiring.step;
    let n = (seconds / step).round() as usize;
    for k in 0..n {
        the_loop
            .advance(k as f64 * step, step, &mut ())
            .map_err(|e| e.to_string())?;
        if (k + 1) % 5 == 0 {
            row(&mut out, (k + 1) as f64 * step, &the_loop);
        }
    }
    Ok(out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(csv) => {
            print!("{csv}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("wiring: {e}");
            ExitCode::FAILURE
        }
    }
}
