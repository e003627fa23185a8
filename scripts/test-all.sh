#!/usr/bin/env bash
# Runs every test of graspq from a fresh clone: Rust (fmt, clippy, unit, integration, doc, CLI,
# the examples) and Python (builds the wheel, installs it into a fresh virtualenv, pytest with the
# docs' snippets and examples/*.py, stub check).
# Needs only the machine's Rust toolchain and python3; installs everything else itself.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
# A fresh clone builds once: no incremental cache (1.7 GB it would never reuse), and debug info
# of line tables only (panics and backtraces keep their file:line; the test profile inherits it
# from dev). On a 2-core machine this took a clean clone's run from 8.4 GB of disk and 16.5 min
# to 3.9 GB and 14.5 min.
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"
export CARGO_PROFILE_DEV_DEBUG="${CARGO_PROFILE_DEV_DEBUG:-line-tables-only}"
# Property tests draw from a fixed seed so that a run is reproducible (override to explore:
# PROPTEST_RNG_SEED=$RANDOM bash scripts/test-all.sh); failures found that way are kept in
# tests/*.proptest-regressions and re-run first.
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261214}"
# The fuzz harnesses (tests/fuzz.rs, crates/graspq-cli/tests/cli/fuzz.rs) run a brief seeded pass
# inside `cargo test` (FUZZ_CASES per target); a long run is `bash scripts/fuzz.sh MINUTES`.
export FUZZ_CASES="${FUZZ_CASES:-256}"
# Each stage prints the seconds since the start, so a slow stage shows in the log.
stage() { echo "== $1 (at ${SECONDS} s)"; }

# The Python virtualenv is made in the background while Rust builds (it waits on the network,
# not the CPU); the Python stage waits for it.
VENV=target/test-venv
rm -rf "$VENV"
mkdir -p target
(
    python3 -m venv "$VENV"
    "$VENV/bin/python" -m pip install --quiet --upgrade pip
    # Test-only dependencies, never the wheel's: trimesh (examples/trimesh_grasp.py), cvxpy (the
    # independent models of the contact-force and task tests), and the `graspq[dataset]` extra,
    # dask[distributed] and pyarrow (tests/python/test_dataset.py on a real LocalCluster).
    "$VENV/bin/python" -m pip install --quiet "maturin>=1.8,<2" "pytest>=7" "numpy>=1.21" "mypy>=1.10" "trimesh>=4" "cvxpy>=1.4" "dask[distributed]>=2023.1" "pyarrow>=12"
) > target/test-venv.log 2>&1 &
VENV_JOB=$!
trap 'kill "$VENV_JOB" 2>/dev/null || true' EXIT

stage "cargo fmt --check"
cargo fmt --all --check
stage "cargo clippy"
cargo clippy --workspace --all-targets --locked -- -D warnings
stage "cargo clippy of the minimal core (no default features: what Q and the distances need)"
cargo clippy -p graspq-core --no-default-features --lib --tests --locked -- -D warnings
stage "cargo test (Rust: core, bindings, facade integration tests, doctests, CLI end to end)"
# One invocation for every package: a second one (e.g. the bindings alone) unifies the
# dependencies' features differently and compiles the core and its dependencies again.
cargo test --workspace --locked
stage "examples/*.rs (each asserts the papers' values; built by cargo test above)"
for example in examples/*.rs; do
    name="$(basename "$example" .rs)"
    echo "-- $name"
    "target/debug/examples/$name"
done

stage "Python: the virtualenv, wheel, pytest, stubtest"
if ! wait "$VENV_JOB"; then
    cat target/test-venv.log
    echo "test-all: the virtualenv could not be made (log above)" >&2
    exit 1
fi
rm -rf target/wheels
"$VENV/bin/maturin" build --release --locked -m crates/graspq-py/Cargo.toml --out target/wheels -i "$VENV/bin/python"
"$VENV/bin/python" -m pip install --quiet --force-reinstall --no-deps target/wheels/graspq-*.whl
# Run from tests/python so no source folder can shadow the installed wheel.
(cd tests/python && "../../$VENV/bin/python" -m pytest -q -p no:cacheprovider .)
(cd tests/python && "../../$VENV/bin/python" -m mypy.stubtest graspq --allowlist stubtest-allowlist.txt)
stage "all tests passed"
