//! Fuzzing of the CLI's JSON inputs (`eval`, `stiffness`, `fixture`, `mesh score`): each case
//! mutates an example file (a value replaced by one of another type or an extreme number, a key
//! removed or added, an element appended) and runs the binary on it. Property: status 0, or
//! status 2 with exactly one `graspq: …` line on stderr; never a panic, an abort or a hang.
//!
//! Seeded (`FUZZ_SEED`, default 0) and sized by `FUZZ_CASES` (default 24 per command); a long
//! run is `scripts/fuzz.sh MINUTES`.
use crate::common::{example, graspq, scratch};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::{Value, json};
use std::time::{Duration, Instant};

fn env(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn wild(rng: &mut ChaCha8Rng, depth: u32) -> Value {
    match rng.random_range(0..16) {
        0 => Value::Null,
        1 => json!(rng.random::<bool>()),
        2 => json!(-1),
        3 => json!(0),
        4 => json!(u64::MAX),
        5 => json!(1.5),
        6 => json!(-1e308),
        7 => json!(1e-320),
        8 => json!(4294967296u64),
        9 => json!(["pcwf", "fpc", "sfce", "w3", "", "q"][rng.random_range(0..6)]),
        10 => json!(rng.random_range(-3.0..3.0)),
        11 if depth < 3 => {
            let n = rng.random_range(0..5);
            Value::Array((0..n).map(|_| wild(rng, depth + 1)).collect())
        }
        12 if depth < 3 => {
            let n = rng.random_range(0..4);
            Value::Array(
                (0..n)
                    .map(|_| json!([rng.random_range(-2.0..2.0), 0.0, 1.0]))
                    .collect(),
            )
        }
        13 => json!({}),
        _ => json!(rng.random_range(-1e6..1e6)),
    }
}

/// One mutation somewhere in `v`.
fn mutate(v: &mut Value, rng: &mut ChaCha8Rng, depth: u32) {
    let descend = depth < 4 && rng.random_bool(0.7);
    match v {
        Value::Object(m) if !m.is_empty() => {
            let keys: Vec<String> = m.keys().cloned().collect();
            let k = keys[rng.random_range(0..keys.len())].clone();
            match rng.random_range(0..10) {
                0 => {
                    m.remove(&k);
                }
                1 => {
                    m.insert("unknown_key".into(), wild(rng, depth));
                }
                _ if descend => mutate(m.get_mut(&k).unwrap(), rng, depth + 1),
                _ => {
                    m.insert(k, wild(rng, depth));
                }
            }
        }
        Value::Array(a) if !a.is_empty() => match rng.random_range(0..10) {
            0 => a.push(wild(rng, depth)),
            1 => {
                a.pop();
            }
            2 => {
                let c = a[rng.random_range(0..a.len())].clone();
                a.push(c);
            }
            _ if descend => {
                let i = rng.random_range(0..a.len());
                mutate(&mut a[i], rng, depth + 1);
            }
            _ => {
                let i = rng.random_range(0..a.len());
                a[i] = wild(rng, depth);
            }
        },
        _ => *v = wild(rng, depth),
    }
}

/// Runs `args` + the mutated file; asserts the property; returns whether it succeeded.
fn run_case(args: &[&str], file: &std::path::Path, text: &str) -> bool {
    std::fs::write(file, text).unwrap();
    let start = Instant::now();
    let mut cmd = graspq();
    cmd.args(args).arg(file).arg("--quiet");
    let out = cmd.output().expect("graspq runs");
    assert!(
        start.elapsed() < Duration::from_secs(60),
        "{args:?} took {:?} on {text}",
        start.elapsed()
    );
    let err = String::from_utf8_lossy(&out.stderr);
    match out.status.code() {
        Some(0) => true,
        Some(2) => {
            assert!(
                err.lines().count() == 1 && err.starts_with("graspq: "),
                "{args:?} on {text}: {err}"
            );
            false
        }
        c => panic!("{args:?} exited with {c:?} on {text}: {err}"),
    }
}

fn fuzz(name: &str, args: &[&str], base: Value) {
    let cases = env("FUZZ_CASES", 24);
    let seed = env("FUZZ_SEED", 0);
    let d = scratch("fuzz");
    let file = d.join(format!("{name}.json"));
    let mut ok = 0;
    for case in 0..cases {
        let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_mul(1_000_003).wrapping_add(case));
        let mut v = base.clone();
        for _ in 0..rng.random_range(1..4) {
            mutate(&mut v, &mut rng, 0);
        }
        ok += run_case(args, &file, &v.to_string()) as u64;
    }
    // Truncated and non-JSON text too.
    let text = base.to_string();
    run_case(args, &file, &text[..text.len() / 2]);
    run_case(args, &file, "\u{feff}{\"contacts\": NaN}");
    eprintln!("{name}: {cases} mutated inputs, {ok} accepted");
}

fn read(name: &str) -> Value {
    serde_json::from_str(&std::fs::read_to_string(example(name)).unwrap()).unwrap()
}

#[test]
fn eval_json() {
    fuzz("eval", &["eval", "--json"], read("grasp_cuboid.json"));
    fuzz("eval_planar", &["eval"], read("grasp_planar.json"));
}

#[test]
fn stiffness_json() {
    fuzz(
        "stiffness",
        &["stiffness", "--json"],
        read("stiffness_box.json"),
    );
    fuzz(
        "stiffness_matrix",
        &["stiffness"],
        read("stiffness_matrix.json"),
    );
}

#[test]
fn fixture_json() {
    fuzz(
        "fixture",
        &["fixture", "--json"],
        read("fixture_quadrilateral.json"),
    );
}

#[test]
fn mesh_score_json() {
    let obj = example("objects").join("cuboid.obj");
    let obj = obj.to_str().unwrap();
    let base = json!({"model": "pcwf", "mu": 0.5, "contacts": [
        {"point": [1.0, -2.0, 15.5], "normal": [0.0, 0.0, -1.0]},
        {"point": [1.0, -2.0, -14.5], "normal": [0.0, 0.0, 1.0]},
        {"point": [41.0, -2.0, 0.5], "normal": [-1.0, 0.0, 0.0]}]});
    fuzz("mesh_score", &["mesh", "score", obj], base);
}
