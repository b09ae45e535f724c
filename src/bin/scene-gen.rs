//! `scene-gen`: write generated scenes as JSON.
//!
//! ```text
//! scene-gen bundled [DIR]                         all bundled scenes into DIR (default scenes/)
//! scene-gen open|forest-sparse|forest-dense|corridor|city [FILE]   one bundled scene
//! scene-gen forest DENSITY GAP RMIN RMAX SEED [FILE]
//! scene-gen corridor WIDTH LENGTH SEED [FILE]
//! scene-gen city BLOCK STREET SEED [FILE]
//! scene-gen slalom COUNT SPACING OFFSET [FILE]
//! ```
//! Without FILE the JSON goes to standard output.

use std::process::ExitCode;

use quadfmu::scene::Scene;
use quadfmu::scene::generate::{self, ForestSpec};

fn number<T: std::str::FromStr>(args: &[String], i: usize, what: &str) -> Result<T, String> {
    args.get(i)
        .ok_or_else(|| format!("missing {what}"))?
        .parse()
        .map_err(|_| format!("{what}: not a number: {}", args[i]))
}

fn write(scene: &Scene, file: Option<&String>) -> Result<(), String> {
    match file {
        Some(path) => std::fs::write(path, scene.to_json()).map_err(|e| format!("{path}: {e}")),
        None => {
            print!("{}", scene.to_json());
            Ok(())
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let kind = args
        .first()
        .ok_or("usage: scene-gen KIND [ARGS] [FILE] (see the source header)")?;
    match kind.as_str() {
        "bundled" => {
            let dir = args.get(1).map(String::as_str).unwrap_or("scenes");
            std::fs::create_dir_all(dir).map_err(|e| format!("{dir}: {e}"))?;
            for name in generate::BUNDLED {
                let path = format!("{dir}/{name}.json");
                write(&generate::bundled(name)?, Some(&path))?;
                eprintln!("wrote {path}");
            }
            Ok(())
        }
        "forest" => {
            let spec = ForestSpec {
                density: number(args, 1, "DENSITY")?,
                min_gap: number(args, 2, "GAP")?,
                radius: (number(args, 3, "RMIN")?, number(args, 4, "RMAX")?),
                height: 5.0,
                seed: number(args, 5, "SEED")?,
            };
            write(&generate::forest(&spec, "forest")?, args.get(6))
        }
        "corridor" if args.len() > 2 => write(
            &generate::corridor(
                number(args, 1, "WIDTH")?,
                number(args, 2, "LENGTH")?,
                number(args, 3, "SEED")?,
            )?,
            args.get(4),
        ),
        "city" if args.len() > 2 => write(
            &generate::city(
                number(args, 1, "BLOCK")?,
                number(args, 2, "STREET")?,
                number(args, 3, "SEED")?,
            )?,
            args.get(4),
        ),
        "slalom" => write(
            &generate::slalom(
                number(args, 1, "COUNT")?,
                number(args, 2, "SPACING")?,
                number(args, 3, "OFFSET")?,
            )?,
            args.get(4),
        ),
        name => write(&generate::bundled(name)?, args.get(1)),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("scene-gen: {message}");
            ExitCode::FAILURE
        }
    }
}
