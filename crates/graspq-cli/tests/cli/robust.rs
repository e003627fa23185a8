//! Bad input and resources end to end: closed pipes, full disks, refused counts and
//! inputs that used to be taken silently. Every failure is one `graspq: …` line, status 2.
use crate::common::{example, fails, graspq, scratch};
use std::io::{BufRead, BufReader};
use std::process::Stdio;

fn cuboid() -> std::path::PathBuf {
    example("objects").join("cuboid.obj")
}

/// The stderr of a failed run is exactly one line starting `graspq: ` (no backtrace).
fn one_line(err: &str) -> &str {
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("graspq: "), "{err}");
    err.trim_end()
}

#[test]
fn a_closed_pipe_ends_the_run_quietly() {
    // `graspq mesh sample cuboid.obj --n 1000000000 | head -1`: streamed, so the first line
    // comes at once, and the closed pipe ends the run with status 0 and nothing on stderr.
    let mut child = graspq()
        .args(["mesh", "sample"])
        .arg(cuboid())
        .args(["--n", "1000000000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.contains('x') && first.contains("nz"), "{first}");
    // the reader is dropped here: the pipe is closed
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
    // The shell's own pipe, as a user types it.
    let cmd = format!(
        "{} mesh sample {} --n 1000000000 --json | head -1",
        env!("CARGO_BIN_EXE_graspq"),
        cuboid().display()
    );
    let out = std::process::Command::new("sh")
        .args(["-c", &cmd])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(String::from_utf8_lossy(&out.stdout), "{\"contacts\": [\n");
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
}

#[test]
fn a_full_disk_is_one_line_and_status_2() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    for args in [
        vec!["mesh", "sample", "--n", "10"],
        vec!["mesh", "sample", "--n", "10", "--json"],
    ] {
        let mut cmd = graspq();
        cmd.args(&args[..2])
            .arg(cuboid())
            .args(&args[2..])
            .stdout(full.try_clone().unwrap());
        let err = fails(&mut cmd);
        assert_eq!(
            one_line(&err),
            "graspq: cannot write to standard output: No space left on device (os error 28)"
        );
    }
    let mut cmd = graspq();
    cmd.args(["eval"])
        .arg(example("grasp_cuboid.json"))
        .stdout(full);
    assert!(one_line(&fails(&mut cmd)).contains("No space left on device"));
}

#[test]
fn bench_refuses_zero_and_too_many_threads() {
    let err = fails(graspq().args(["bench", "--threads", "0", "--count", "1"]));
    assert_eq!(one_line(&err), "graspq: --threads must be >= 1 (got 0)");
    let err = fails(graspq().args(["bench", "--threads", "10000", "--count", "1"]));
    assert!(
        one_line(&err).starts_with("graspq: --threads = 10000 exceeds the limit of 256"),
        "{err}"
    );
    let err = fails(graspq().args(["bench", "--edges", "4294967296", "--count", "1"]));
    assert!(one_line(&err).contains("cone_edges = 4294967296 exceeds the limit of 4096"));
    let err = fails(graspq().args(["bench", "--count", "100000000"]));
    assert!(
        one_line(&err).contains("--count = 100000000 exceeds"),
        "{err}"
    );
}

#[test]
fn eval_needs_mu_for_frictional_contacts() {
    let d = scratch("robust-eval");
    let f = d.join("no_mu.json");
    std::fs::write(
        &f,
        r#"{"contacts": [
            {"point": [1, 0, 0], "normal": [-1, 0, 0], "model": "pcwf", "mu": 0.5},
            {"point": [-1, 0, 0], "normal": [1, 0, 0], "model": "pcwf"}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert_eq!(
        one_line(&err),
        format!(
            "graspq: {}: cannot parse contacts[1]: mu is missing: a \"pcwf\" contact needs it",
            f.display()
        )
    );
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0], "model": "sfce", "mu": 0.5}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(
        one_line(&err).contains("cannot parse contacts[0]: mu_s is missing"),
        "{err}"
    );
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0], "model": "PCWF2", "mu": 0.5}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert_eq!(
        one_line(&err),
        format!(
            "graspq: {}: contacts[0].model \"PCWF2\" is not known; expected one of \"fpc\", \"pcwf\", \"sfcl\", \"sfce\"",
            f.display()
        )
    );
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0], "model": "fpc"}], "cone_edges": 100000}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(one_line(&err).contains("cone_edges = 100000 exceeds the limit of 4096"));
}

#[test]
fn float_face_indices_and_missing_files_are_named() {
    let d = scratch("robust-faces");
    let f = d.join("float.obj");
    std::fs::write(
        &f,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1.5 2 3\nf 1 2 4\n",
    )
    .unwrap();
    let err = fails(graspq().args(["mesh", "sample"]).arg(&f));
    assert!(
        one_line(&err).starts_with(&format!("graspq: cannot parse {}: ", f.display())),
        "{err}"
    );
    let err = fails(graspq().args(["mesh", "sample", "/nonexistent/part.stl"]));
    assert_eq!(
        one_line(&err),
        "graspq: cannot read /nonexistent/part.stl: No such file or directory"
    );
}

#[test]
fn search_and_fixture_counts_are_limited() {
    let err = fails(
        graspq()
            .args(["mesh", "search"])
            .arg(cuboid())
            .args(["--criterion", "w3"]),
    );
    assert_eq!(
        one_line(&err),
        "graspq: --criterion \"w3\" is not known; expected one of \"w1\", \"wm\", \"q\""
    );
    let err = fails(
        graspq()
            .args(["mesh", "search"])
            .arg(cuboid())
            .args(["--starts", "1000000000"]),
    );
    assert!(one_line(&err).contains("--starts = 1000000000 exceeds the limit of 10000"));
    let err = fails(
        graspq()
            .args(["mesh", "search"])
            .arg(cuboid())
            .args(["--contacts", "1000000000"]),
    );
    assert!(one_line(&err).contains("--contacts = 1000000000 exceeds the limit of 1024"));
    let d = scratch("robust-fixture");
    let f = d.join("big.json");
    let v: Vec<[f64; 2]> = (0..400)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 400.0;
            [a.cos(), a.sin()]
        })
        .collect();
    std::fs::write(&f, serde_json::json!({ "vertices": v }).to_string()).unwrap();
    let err = fails(graspq().arg("fixture").arg(&f));
    assert_eq!(
        one_line(&err).split_once(": vertices = ").map(|(a, _)| a),
        Some(format!("graspq: {}", f.display()).as_str()),
        "{err}"
    );
    assert!(one_line(&err).contains("vertices = 400 exceeds the limit of 311"));
}
