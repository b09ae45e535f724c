//! The files of `src/model/` depend on each other one way: no import cycle. A file depends on
//! another when its code (comments and `#[cfg(test)]` parts left out) names it through
//! `super::` or `crate::model::`, directly (`super::store::Store`) or by an item `mod.rs`
//! re-exports from it (`super::Store`); an item defined in `mod.rs` itself is a dependency on
//! `mod.rs`, and `mod.rs` depends on the files whose re-exported items its own code uses.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

/// The code of a file: up to its first `#[cfg(test)]`, without comment lines.
fn code_of(source: &str) -> String {
    source
        .lines()
        .take_while(|line| line.trim() != "#[cfg(test)]")
        .filter(|line| !line.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

fn identifier(text: &str) -> &str {
    text.split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .next()
        .unwrap_or("")
}

/// The leading identifiers of a path's next segment: `x::...` gives [x], `{a, b::c}` [a, b].
fn segment_roots(rest: &str) -> Vec<String> {
    let Some(inner) = rest.strip_prefix('{') else {
        return vec![identifier(rest).to_owned()];
    };
    let (mut depth, mut element, mut roots) = (0, String::new(), Vec::new());
    for c in inner.chars() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                roots.push(identifier(element.trim()).to_owned());
                element.clear();
                continue;
            }
            _ => {}
        }
        element.push(c);
    }
    roots.push(identifier(element.trim()).to_owned());
    roots.retain(|r| !r.is_empty() && r != "self");
    roots
}

/// The items `mod.rs` re-exports (`pub use file::{a, b};`), by the file they come from.
fn reexports(mod_code: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    for statement in mod_code.split("pub use ").skip(1) {
        let statement = statement.split(';').next().unwrap_or("");
        let Some((file, rest)) = statement.split_once("::") else {
            continue;
        };
        let names = match rest.trim().strip_prefix('{') {
            Some(_) => segment_roots(rest.trim()),
            None => vec![rest.trim().rsplit("::").next().unwrap_or("").to_owned()],
        };
        for name in names {
            map.insert(name, file.trim().to_owned());
        }
    }
    map
}

/// Every file's dependencies (by file stem; `mod` for `mod.rs`), from the sources by stem.
fn dependencies(sources: &BTreeMap<String, String>) -> BTreeMap<String, BTreeSet<String>> {
    let code: BTreeMap<&str, String> = sources.iter().map(|(f, s)| (f.as_str(), code_of(s))).collect();
    let exported = reexports(code.get("mod").map_or("", String::as_str));
    let resolve = |name: &str| -> String {
        if sources.contains_key(name) {
            name.to_owned()
        } else {
            exported.get(name).cloned().unwrap_or_else(|| "mod".to_owned())
        }
    };
    let mut graph = BTreeMap::new();
    for (&file, text) in &code {
        let mut deps = BTreeSet::new();
        if file == "mod" {
            // its own code: everything but the `mod` and `pub use` statements
            let own: String = text
                .split(';')
                .filter(|s| {
                    let s = s.trim_start();
                    !(s.starts_with("pub use ") || s.starts_with("mod ") || s.starts_with("pub mod "))
                })
                .collect();
            let words: BTreeSet<&str> = own.split(|c: char| !(c.is_alphanumeric() || c == '_')).collect();
            for (name, from) in &exported {
                if words.contains(name.as_str()) {
                    deps.insert(from.clone());
                }
            }
        } else {
            for prefix in ["super::", "crate::model::"] {
                for rest in text.split(prefix).skip(1) {
                    for root in segment_roots(rest) {
                        deps.insert(resolve(&root));
                    }
                }
            }
        }
        deps.remove(file);
        graph.insert(file.to_owned(), deps);
    }
    graph
}

/// A cycle of the graph, as a path that starts and ends at the same file, if there is one.
fn cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(start) = path.iter().position(|n| n == node) {
            let mut found = path[start..].to_vec();
            found.push(node.to_owned());
            return Some(found);
        }
        if done.contains(node) {
            return None;
        }
        path.push(node.to_owned());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(found) = visit(next, graph, path, done) {
                return Some(found);
            }
        }
        path.pop();
        done.insert(node.to_owned());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|node| visit(node, graph, &mut Vec::new(), &mut done))
}

fn model_sources() -> BTreeMap<String, String> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src/model");
    std::fs::read_dir(&dir)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|e| e == "rs"))
        .map(|path| {
            let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
            (stem, std::fs::read_to_string(&path).unwrap())
        })
        .collect()
}

fn sources(files: &[(&str, &str)]) -> BTreeMap<String, String> {
    files.iter().map(|(f, s)| (f.to_string(), s.to_string())).collect()
}

#[test]
fn the_model_files_import_each_other_without_a_cycle() {
    let graph = dependencies(&model_sources());
    assert_eq!(cycle(&graph), None, "{graph:#?}");
    // the split of the erased model, its static info and the structure probe points one way
    let deps = |file: &str| graph[file].clone();
    assert!(
        deps("info").contains("erased") && deps("info").contains("structure"),
        "{graph:#?}"
    );
    assert!(deps("structure").contains("erased") && !deps("structure").contains("info"));
    assert!(!deps("erased").contains("info") && !deps("erased").contains("structure"));
}

#[test]
fn a_cycle_through_a_reexport_or_a_path_is_found() {
    let through_reexport = sources(&[
        ("mod", "pub use a::A;\npub use b::B;\n"),
        ("a", "use super::B;\n"),
        ("b", "pub fn f() -> super::A { todo() }\n"),
    ]);
    let found = cycle(&dependencies(&through_reexport)).unwrap();
    assert_eq!(found.first(), found.last());
    assert!(
        found.contains(&"a".to_owned()) && found.contains(&"b".to_owned()),
        "{found:?}"
    );
    // through mod.rs's own items, and with a brace group
    let through_mod = sources(&[
        ("mod", "pub use a::A;\npub trait T { fn f(&self) -> A; }\n"),
        ("a", "use super::{T, a_helper};\n"),
    ]);
    assert!(cycle(&dependencies(&through_mod)).is_some());
    // comments and tests do not count
    let only_in_tests = sources(&[
        ("mod", "pub use a::A;\n"),
        (
            "a",
            "// super::b::X\n#[cfg(test)]\nmod tests { use super::super::b::X; }\n",
        ),
        ("b", "use super::A;\n"),
    ]);
    assert_eq!(cycle(&dependencies(&only_in_tests)), None);
}
