//! `docs/design.md` describes the code's shape, so every file, folder and module it names must
//! exist: a rename that leaves the design document behind fails here.
use std::path::{Path, PathBuf};

/// Every file and folder of the repository (relative, `/`-separated), without `target/` and
/// hidden folders.
fn tree(root: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![PathBuf::new()];
    while let Some(rel) = stack.pop() {
        for e in std::fs::read_dir(root.join(&rel)).unwrap() {
            let e = e.unwrap();
            let name = e.file_name().to_string_lossy().into_owned();
            if name.starts_with('.') || (rel.as_os_str().is_empty() && name == "target") {
                continue;
            }
            let r = rel.join(&name);
            out.push(r.to_string_lossy().replace('\\', "/"));
            if e.file_type().unwrap().is_dir() {
                stack.push(r);
            }
        }
    }
    out
}

/// Whether `name` (a path as the document writes it, perhaps relative to a crate's source or
/// a module's folder) is the tail of a path of the tree.
fn names_a_path(tree: &[String], name: &str) -> bool {
    let name = name.trim_end_matches('/');
    tree.iter()
        .any(|p| p == name || p.ends_with(&format!("/{name}")))
}

/// The source file of the core's module `path` (`["wrench", "names"]`), if it has one.
fn module_file(core: &Path, path: &[&str]) -> Option<PathBuf> {
    let rel: PathBuf = path.iter().collect();
    let file = core.join(&rel).with_extension("rs");
    let dir = core.join(&rel).join("mod.rs");
    [file, dir].into_iter().find(|p| p.is_file())
}

/// Whether `text` defines an item named `name` (the whole name: `fn distance_of` is not
/// `fn distance_of_columns`).
fn defines(text: &str, name: &str) -> bool {
    ["fn", "struct", "enum", "trait", "type", "const", "mod"]
        .iter()
        .any(|k| {
            let head = format!("{k} {name}");
            text.match_indices(&head).any(|(i, _)| {
                let next = text[i + head.len()..].chars().next();
                !next.is_some_and(|c| c.is_alphanumeric() || c == '_')
            })
        })
}

fn is_path_like(t: &str) -> bool {
    let exts = [
        ".rs", ".py", ".pyi", ".md", ".toml", ".sh", ".txt", ".json", ".obj", ".stl",
    ];
    !t.contains('*')
        && !t.contains('<')
        && !t.starts_with("http")
        && (exts.iter().any(|x| t.ends_with(x)) || (t.ends_with('/') && t.len() > 1))
}

#[test]
fn every_file_and_module_design_md_names_exists() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let core = root.join("crates/graspq-core/src");
    let text = std::fs::read_to_string(root.join("docs/design.md")).unwrap();
    let tree = tree(root);
    let mut names: Vec<String> = text
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_owned)
        .collect();
    // the workspace table: the first word of each line of the first code block
    if let Some(block) = text.split("```").nth(1) {
        names.extend(
            block
                .lines()
                .filter_map(|l| l.split_whitespace().next())
                .map(str::to_owned),
        );
    }
    // links to other pages: `](page.md#anchor)`
    for link in text.split("](").skip(1) {
        let target = link.split([')', '#']).next().unwrap_or("");
        if !target.is_empty() && !target.starts_with("http") {
            names.push(format!("docs/{target}"));
        }
    }
    let (mut paths, mut modules, mut missing) = (0, 0, Vec::new());
    for name in &names {
        let name = name.trim_matches(['(', ')', ',', '.', ';', ':']);
        if is_path_like(name) {
            paths += 1;
            if !names_a_path(&tree, name) {
                missing.push(format!("file or folder `{name}`"));
            }
        } else if let Some(rest) = name
            .strip_prefix("graspq_core::")
            .or_else(|| name.strip_prefix("graspq::"))
            .or(Some(name))
            .filter(|n| {
                n.contains("::")
                    && n.split("::").all(|s| {
                        !s.is_empty() && s.chars().all(|c| c.is_ascii_lowercase() || c == '_')
                    })
            })
        {
            modules += 1;
            let segs: Vec<&str> = rest.split("::").collect();
            let whole = module_file(&core, &segs).is_some();
            let item = module_file(&core, &segs[..segs.len() - 1]).is_some_and(|f| {
                defines(&std::fs::read_to_string(f).unwrap(), segs[segs.len() - 1])
            });
            if !whole && !item {
                missing.push(format!("module or item `{name}`"));
            }
        }
    }
    assert!(
        paths > 50 && modules > 3,
        "{paths} paths, {modules} modules read"
    );
    assert!(
        missing.is_empty(),
        "docs/design.md names what does not exist:\n{}",
        missing.join("\n")
    );
}
