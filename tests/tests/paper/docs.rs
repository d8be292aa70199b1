//! The docs are true where a test can tell: the README stays a front page (under 250 lines,
//! the rest in docs/), and every file or folder the README and ARCHITECTURE.md name exists.

use std::path::Path;

/// The README's length limit: what a newcomer reads first; the long tables live in docs/.
const README_MAX_LINES: usize = 250;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ is in the workspace")
}

fn read(name: &str) -> String {
    std::fs::read_to_string(root().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The repository paths a markdown text names: its links (not web addresses or anchors) and
/// its code spans that start at a top-level folder, without a glob or a line number.
fn named_paths(text: &str, base: &str) -> Vec<String> {
    let mut out = Vec::new();
    for link in text.split("](").skip(1) {
        let target = link.split(')').next().unwrap_or("");
        let target = target.split('#').next().unwrap_or("");
        if !target.is_empty() && !target.contains("://") {
            out.push(format!("{base}{target}"));
        }
    }
    for span in text.split('`').skip(1).step_by(2) {
        let first = span.split_whitespace().next().unwrap_or("");
        let tops = ["crates/", "web/", "tests/", "docs/", ".ci/", ".clippy.toml"];
        if span == first
            && tops.iter().any(|t| first.starts_with(t))
            && !first.contains(['*', '{', '<', ':'])
        {
            out.push(first.to_string());
        }
    }
    out
}

/// The build's outputs, as `.gitignore` lists them (`/web/pkg`, `/dist`, ...): the docs may
/// name them, and they exist only after a build, so a fresh clone (CI's) has none of them.
fn generated_roots() -> Vec<String> {
    read(".gitignore")
        .lines()
        .filter_map(|l| l.trim().strip_prefix('/'))
        .map(|l| l.trim_end_matches('/').to_string())
        .filter(|l| !l.is_empty())
        .collect()
}

/// Whether a named path is in the repository or is one of the build's outputs.
fn is_present(path: &str, generated: &[String]) -> bool {
    let p = path.trim_end_matches('/');
    root().join(p).exists()
        || generated
            .iter()
            .any(|g| p == g || p.starts_with(&format!("{g}/")))
}

#[test]
fn a_build_output_counts_as_named_but_a_missing_file_does_not() {
    // CI's clean clone failed on ARCHITECTURE.md's `web/pkg/`, which only a build makes.
    let generated = generated_roots();
    assert!(is_present("web/pkg/", &generated));
    assert!(is_present(
        "web/pkg-on-demand/power_assist_web_on_demand.js",
        &generated
    ));
    assert!(is_present("web/index.html", &generated));
    assert!(!is_present("web/pkgs/", &generated));
    assert!(!is_present("web/no-such-module.js", &generated));
}

#[test]
fn the_readme_is_a_front_page() {
    let lines = read("README.md").lines().count();
    assert!(
        lines <= README_MAX_LINES,
        "README.md has {lines} lines (at most {README_MAX_LINES}: the long tables belong in docs/)"
    );
}

#[test]
fn every_path_the_readme_and_architecture_name_exists() {
    let generated = generated_roots();
    let mut checked = 0;
    for (file, base) in [("README.md", ""), ("ARCHITECTURE.md", "")] {
        for p in named_paths(&read(file), base) {
            assert!(
                is_present(&p, &generated),
                "{file} names {p}, which does not exist"
            );
            checked += 1;
        }
    }
    for doc in std::fs::read_dir(root().join("docs")).unwrap().flatten() {
        let name = doc.file_name().to_string_lossy().into_owned();
        if name.ends_with(".md") {
            for p in named_paths(&read(&format!("docs/{name}")), "docs/") {
                // A link in docs/ is relative to docs/; a code span names a path from the root.
                let ok = is_present(&p, &generated)
                    || is_present(p.trim_start_matches("docs/"), &generated);
                assert!(ok, "docs/{name} names {p}, which does not exist");
                checked += 1;
            }
        }
    }
    assert!(
        checked > 40,
        "only {checked} paths found: the extraction is broken"
    );
}
