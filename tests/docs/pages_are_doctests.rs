//! Every page of README.md and docs/*.md that has a ```rust block is included by `src/lib.rs` as
//! a `#[cfg(doctest)]` item, so its blocks compile and run under `cargo test --doc`: a new page
//! with Rust in it cannot be left out.
use std::path::{Path, PathBuf};

#[test]
fn every_page_with_rust_blocks_is_included_as_doctests() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib = std::fs::read_to_string(root.join("src/lib.rs")).unwrap();
    let mut pages: Vec<PathBuf> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    pages.push(root.join("README.md"));
    let mut with_rust = 0;
    for page in &pages {
        let text = std::fs::read_to_string(page).unwrap();
        if !text.lines().any(|l| l.trim_end() == "```rust") {
            continue;
        }
        with_rust += 1;
        let rel = page.strip_prefix(root).unwrap().to_string_lossy();
        let include = format!("#[doc = include_str!(\"../{rel}\")]");
        assert!(
            lib.contains(&include),
            "{rel} has rust blocks but src/lib.rs does not include it: add \
             `#[cfg(doctest)] {include} struct …;`"
        );
    }
    assert!(with_rust >= 4, "{with_rust} pages with rust blocks");
}
