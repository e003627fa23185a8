//! The documentation's command lines run: every `graspq …` line of a ```sh block in README.md
//! and docs/*.md (and `cargo run --release -p graspq-cli -- …`, the same binary), and every
//! ```json block of docs/schema.md through the command its label names.
//!
//! A command line either runs here, in a scratch folder where `examples/` is the repository's
//! (so the files it writes are thrown away), and must exit with status 0 and print every
//! number of 4 or more decimals its comment shows; or it is in [`SKIPPED`] with the reason.
//! A line that is neither fails the test, and so does a [`SKIPPED`] or [`EXPECTED`] entry no
//! page has any more: the list cannot drift from the pages.
use crate::common::{Scratch, graspq, scratch};
use std::path::{Path, PathBuf};

/// Command lines the docs show that are not run here, and why.
const SKIPPED: &[(&str, &str)] = &[
    (
        "graspq demo",
        "every section: slow in a debug build; each section runs below or in cli/fixture.rs, \
         cli/mesh.rs and cli/pictures.rs",
    ),
    (
        "graspq demo --only zq_hammer",
        "two hammer searches; run with the same assertions by cli/mesh.rs",
    ),
    (
        "graspq bench --count 100 --threads 2",
        "a timing; cli/robust.rs runs `bench` on small counts",
    ),
];

/// What a command's output must contain besides the numbers of its comment.
const EXPECTED: &[(&str, &[&str])] = &[
    (
        "graspq stiffness examples/stiffness_pentagon.json",
        &["2.335522", "rotational"],
    ),
    (
        "graspq eval examples/grasp_cuboid.json --json",
        &["\"distances\"", "-2.8854"],
    ),
    (
        "graspq eval examples/grasp_cuboid.json",
        &["-2.8854", "-11.4535"],
    ),
    (
        "graspq fixture examples/fixture_quadrilateral.json --fingers 4 --svg quad.svg",
        &["Q = 1.683772", "[0, 0, 1, 3]"],
    ),
    ("graspq demo --only lbr_example1", &["2.3355"]),
];

/// The repository's root.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The pages whose command lines are run: README.md and docs/*.md.
fn pages() -> Vec<PathBuf> {
    let mut pages = vec![root().join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

/// The blocks fenced as ```lang of `text`, each with the line before its fence.
fn blocks<'a>(text: &'a str, lang: &str) -> Vec<(&'a str, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let fence = format!("```{lang}");
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].trim_end() == fence {
            let label = if i > 0 { lines[i - 1] } else { "" };
            let end = (i + 1..lines.len())
                .find(|&j| lines[j].starts_with("```"))
                .expect("a closed fence");
            out.push((label, lines[i + 1..end].join("\n") + "\n"));
            i = end;
        }
        i += 1;
    }
    out
}

/// A command line of a ```sh block: `(the command without its comment, the comment)`, with
/// `cargo run --release -p graspq-cli --` read as `graspq`; `None` for other lines.
fn command_line(line: &str) -> Option<(String, String)> {
    let (cmd, comment) = line.split_once(" #").unwrap_or((line, ""));
    let cmd = cmd.trim();
    let cmd = match cmd.strip_prefix("cargo run --release -p graspq-cli --") {
        Some(rest) => format!("graspq{rest}"),
        None => cmd.to_string(),
    };
    (cmd == "graspq" || cmd.starts_with("graspq ")).then(|| (cmd, comment.trim().to_string()))
}

/// Every command line of every page, with its page's name.
fn doc_commands() -> Vec<(String, String, String)> {
    let mut out = Vec::new();
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        let name = page.file_name().unwrap().to_string_lossy().into_owned();
        for (_, body) in blocks(&text, "sh") {
            for line in body.lines() {
                if let Some((cmd, comment)) = command_line(line) {
                    out.push((name.clone(), cmd, comment));
                }
            }
        }
    }
    out
}

/// The numbers of 4 or more decimals in `text` (those a reader would compare).
fn shown_numbers(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let starts = chars[i].is_ascii_digit()
            || (chars[i] == '-' && chars.get(i + 1).is_some_and(char::is_ascii_digit));
        if starts && (i == 0 || !chars[i - 1].is_alphanumeric()) {
            let mut j = i + 1;
            while j < chars.len() && (chars[j].is_ascii_digit() || chars[j] == '.') {
                j += 1;
            }
            let s: String = chars[i..j].iter().collect();
            let s = s.trim_end_matches('.');
            if s.split_once('.').is_some_and(|(_, d)| d.len() >= 4) {
                out.push(s.replace('−', "-"));
            }
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// A scratch folder whose `examples/` is the repository's.
fn workdir(what: &str) -> Scratch {
    let dir = scratch(what);
    std::os::unix::fs::symlink(root().join("examples"), dir.join("examples")).unwrap();
    dir
}

/// Runs `cmd` (a `graspq …` line) in `dir`; its status, stdout and stderr.
fn run(cmd: &str, dir: &Path) -> (Option<i32>, String, String) {
    let args: Vec<&str> = cmd.split_whitespace().skip(1).collect();
    let out = graspq()
        .args(&args)
        .arg("--quiet")
        .current_dir(dir)
        .output()
        .expect("graspq runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn shown_numbers_are_those_with_four_decimals() {
    assert_eq!(
        shown_numbers("Q = 2.335522, λ = 1, d = -7.0747 (0.5)"),
        ["2.335522", "-7.0747"]
    );
    assert_eq!(
        command_line("cargo run --release -p graspq-cli -- demo   # all"),
        Some(("graspq demo".into(), "all".into()))
    );
    assert_eq!(command_line("target/test-venv/bin/pip install scipy"), None);
}

#[test]
fn every_command_line_of_the_docs_runs_and_prints_what_it_says() {
    let commands = doc_commands();
    assert!(commands.len() >= 15, "{} command lines", commands.len());
    let dir = workdir("docs");
    let mut failures = Vec::new();
    for (page, cmd, comment) in &commands {
        if SKIPPED.iter().any(|(c, _)| c == cmd) {
            continue;
        }
        let (status, stdout, stderr) = run(cmd, &dir);
        if status != Some(0) {
            failures.push(format!("{page}: `{cmd}` exited {status:?}: {stderr}"));
            continue;
        }
        let extra = EXPECTED
            .iter()
            .filter(|(c, _)| c == cmd)
            .flat_map(|(_, e)| *e);
        for want in shown_numbers(comment)
            .iter()
            .map(String::as_str)
            .chain(extra.copied())
        {
            if !stdout.contains(want) {
                failures.push(format!(
                    "{page}: `{cmd}` does not print {want:?}:\n{stdout}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    // every entry of the lists is still on a page
    for c in SKIPPED
        .iter()
        .map(|(c, _)| c)
        .chain(EXPECTED.iter().map(|(c, _)| c))
    {
        assert!(
            commands.iter().any(|(_, d, _)| d == c),
            "`{c}` is listed here but on no page"
        );
    }
}

/// The label of a ```json block of docs/schema.md, the HTML comment on the line before it:
/// `<!-- run: graspq eval FILE --json; expect: -2.8854, true; status: 2; file: examples/x.json -->`.
/// `run` is required (`FILE` is the block, written to a scratch file); `expect` lists what
/// stdout (stderr when `status` is not 0) must contain; `status` defaults to 0; with `file`,
/// the block must be that file of the repository, byte for byte, and runs as that file.
#[derive(Debug, Default)]
struct Label {
    run: String,
    expect: Vec<String>,
    status: i32,
    file: Option<String>,
}

fn label(line: &str) -> Option<Label> {
    let inner = line
        .trim()
        .strip_prefix("<!--")?
        .strip_suffix("-->")?
        .trim();
    let mut l = Label::default();
    for part in inner.split("; ") {
        let (key, value) = part.split_once(": ")?;
        match key.trim() {
            "run" => l.run = value.trim().to_string(),
            "expect" => l.expect = value.split(", ").map(|s| s.trim().to_string()).collect(),
            "status" => l.status = value.trim().parse().ok()?,
            "file" => l.file = Some(value.trim().to_string()),
            _ => return None,
        }
    }
    (!l.run.is_empty()).then_some(l)
}

#[test]
fn every_json_block_of_the_schema_page_is_accepted_by_the_command_it_names() {
    let text = std::fs::read_to_string(root().join("docs/schema.md")).unwrap();
    let json = blocks(&text, "json");
    assert!(json.len() >= 8, "{} JSON blocks", json.len());
    let dir = workdir("schema");
    let mut failures = Vec::new();
    let mut commands = std::collections::BTreeSet::new();
    for (k, (line, body)) in json.iter().enumerate() {
        let Some(l) = label(line) else {
            failures.push(format!(
                "JSON block {k} has no `<!-- run: … -->` label: {line:?}"
            ));
            continue;
        };
        assert!(
            serde_json::from_str::<serde_json::Value>(body).is_ok(),
            "block {k} is not JSON"
        );
        let path = match &l.file {
            Some(f) => {
                let on_disk = std::fs::read_to_string(root().join(f)).unwrap();
                if on_disk != *body {
                    failures.push(format!("block {k} is not {f} as the repository has it"));
                }
                f.clone()
            }
            None => {
                let p = dir.join(format!("block{k}.json"));
                std::fs::write(&p, body).unwrap();
                p.display().to_string()
            }
        };
        let cmd = l.run.replace("FILE", &path);
        commands.insert(cmd.split_whitespace().nth(1).unwrap_or("").to_string());
        let (status, stdout, stderr) = run(&cmd, &dir);
        if status != Some(l.status) {
            failures.push(format!("block {k}: `{cmd}` exited {status:?}: {stderr}"));
            continue;
        }
        let shown = if l.status == 0 { &stdout } else { &stderr };
        for want in &l.expect {
            if !shown.contains(want.as_str()) {
                failures.push(format!(
                    "block {k}: `{cmd}` does not print {want:?}:\n{shown}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    // one document per command that reads contacts, and the fixture's
    for c in ["stiffness", "eval", "fixture", "mesh"] {
        assert!(commands.contains(c), "no JSON block runs `graspq {c}`");
    }
}
