//! `cargo run --release -p fmu-build`: builds the quadfmu shared library in release against a
//! glibc 2.17 baseline (`cargo zigbuild` and zig from `.venv`), writes every modelDescription.xml
//! into `modelDescription/`, lays out each FMU and zips it to `dist/fmi2/<modelIdentifier>.fmu`
//! and `dist/fmi3/<modelIdentifier>.fmu`, and lists them all in `dist/manifest.json` (see
//! `manifest.rs`).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use anyhow::{Context, Result, bail};
use quadfmu::description::{fmi2_model_description, fmi3_model_description};
use quadfmu::fmus::registry;
use zip::write::SimpleFileOptions;

mod manifest;

/// The repository root (the parent of this crate).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// The target the shipped library is built for: x86_64 Linux against a glibc 2.17 baseline
/// (manylinux2014), so the FMUs load on RHEL 7-9, Ubuntu 20.04, Debian 11 and later.
const TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

/// Builds the library with `cargo zigbuild` (zig links it against glibc 2.17's symbol versions);
/// both tools come from `.venv`, installed by `scripts/setup.sh`. There is no fallback to a
/// plain `cargo build`: that would ship a library needing the build machine's glibc.
fn build_library(root: &Path) -> Result<PathBuf> {
    let venv = root.join(".venv").join("bin");
    let zigbuild = venv.join("cargo-zigbuild");
    let python = venv.join("python");
    if !zigbuild.is_file() || !python.is_file() {
        bail!(
            "{} or {} is missing: run scripts/setup.sh (it installs cargo-zigbuild and zig into .venv)",
            zigbuild.display(),
            python.display()
        );
    }
    let zig = Command::new(&python)
        .args(["-m", "ziglang", "version"])
        .output()
        .with_context(|| format!("running {} -m ziglang version", python.display()))?;
    if !zig.status.success() {
        bail!(
            "zig is missing ({} -m ziglang version failed: {}): run scripts/setup.sh",
            python.display(),
            String::from_utf8_lossy(&zig.stderr).trim()
        );
    }
    let status = Command::new(&zigbuild)
        .args(["zigbuild", "--release", "--lib", "-p", "quadfmu", "--target", TARGET])
        // zig is the venv's `ziglang` package, run as `python -m ziglang`
        .env("CARGO_ZIGBUILD_PYTHON_PATH", &python)
        .current_dir(root)
        .status()
        .with_context(|| format!("running {}", zigbuild.display()))?;
    if !status.success() {
        bail!("cargo zigbuild --release -p quadfmu --target {TARGET} failed ({status})");
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let library = target
        .join("x86_64-unknown-linux-gnu")
        .join("release")
        .join("libquadfmu.so");
    if !library.is_file() {
        bail!("the built library is not at {}", library.display());
    }
    Ok(library)
}

/// Writes `contents` to `path` only when it differs (keeps mtimes of unchanged files).
fn write_if_changed(path: &Path, contents: &str) -> Result<()> {
    if fs::read_to_string(path).ok().as_deref() == Some(contents) {
        return Ok(());
    }
    if let Some(dir) = path.parent() {
        fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    fs::write(path, contents).with_context(|| format!("writing {}", path.display()))
}

/// Every file under `dir`, relative paths, sorted (deterministic archives).
fn files_under(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    if !dir.is_dir() {
        return Ok(out);
    }
    let mut stack = vec![dir.to_path_buf()];
    while let Some(current) = stack.pop() {
        for entry in fs::read_dir(&current).with_context(|| format!("reading {}", current.display()))? {
            let path = entry?.path();
            if path.is_dir() {
                stack.push(path);
            } else {
                out.push(path.strip_prefix(dir)?.to_path_buf());
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Folders of the repository shipped in an FMU's `resources/`: (modelIdentifier, source, target).
const RESOURCES: &[(&str, &str, &str)] = &[
    ("Quadrotor", "airframes", "airframes"),
    ("ProximitySensors", "scenes", "scenes"),
    ("DepthSections", "scenes", "scenes"),
    ("PersonTarget", "scenes", "scenes"),
    ("PersonFollowing", "scenes", "scenes"),
    ("ApfNavigator", "scenes", "scenes"),
];

/// (path inside `resources/`, file on disk) for every resource file of `identifier`.
fn resource_files(root: &Path, identifier: &str) -> Result<Vec<(String, PathBuf)>> {
    let mut files = Vec::new();
    for (id, source, target) in RESOURCES {
        if *id != identifier {
            continue;
        }
        let dir = root.join(source);
        for relative in files_under(&dir)? {
            let name = format!("{target}/{}", relative.to_string_lossy().replace('\\', "/"));
            files.push((name, dir.join(relative)));
        }
    }
    Ok(files)
}

fn pack(
    fmu: &Path,
    model_description: &str,
    binary_dir: &str,
    identifier: &str,
    library: &[u8],
    resources: &[(String, PathBuf)],
) -> Result<()> {
    if let Some(dir) = fmu.parent() {
        fs::create_dir_all(dir)?;
    }
    let file = fs::File::create(fmu).with_context(|| format!("creating {}", fmu.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    zip.start_file("modelDescription.xml", options)?;
    zip.write_all(model_description.as_bytes())?;
    zip.start_file(
        format!("binaries/{binary_dir}/{identifier}.so"),
        options.unix_permissions(0o755),
    )?;
    zip.write_all(library)?;
    for (name, path) in resources {
        zip.start_file(format!("resources/{name}"), options)?;
        zip.write_all(&fs::read(path).with_context(|| format!("reading {}", path.display()))?)?;
    }
    zip.finish()?;
    Ok(())
}

fn run() -> Result<()> {
    let root = root();
    let library_path = build_library(&root)?;
    let library = fs::read(&library_path).with_context(|| format!("reading {}", library_path.display()))?;
    let mut entries = Vec::new();
    for info in registry() {
        let id = info.identifier;
        let xml2 = fmi2_model_description(info);
        let xml3 = fmi3_model_description(info);
        write_if_changed(&root.join("modelDescription/fmi2").join(format!("{id}.xml")), &xml2)?;
        write_if_changed(&root.join("modelDescription/fmi3").join(format!("{id}.xml")), &xml3)?;
        let resources = resource_files(&root, id)?;
        pack(
            &root.join("dist/fmi2").join(format!("{id}.fmu")),
            &xml2,
            "linux64",
            id,
            &library,
            &resources,
        )?;
        pack(
            &root.join("dist/fmi3").join(format!("{id}.fmu")),
            &xml3,
            "x86_64-linux",
            id,
            &library,
            &resources,
        )?;
        println!(
            "packed dist/fmi2/{id}.fmu and dist/fmi3/{id}.fmu ({} variables, token {})",
            info.variables.len(),
            info.token
        );
        entries.push(manifest::entry(info, &[("fmi2", &xml2), ("fmi3", &xml3)]));
    }
    let text = manifest::manifest(entries).context("serializing the manifest")?;
    fs::write(root.join("dist/manifest.json"), text).context("writing dist/manifest.json")?;
    println!("wrote dist/manifest.json ({} models)", registry().len());
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("fmu-build: {error:#}");
            ExitCode::FAILURE
        }
    }
}
