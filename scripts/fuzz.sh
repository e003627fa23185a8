#!/usr/bin/env bash
# A long fuzz run of graspq: the parsers (OBJ, STL), the numeric entry points and the CLI's JSON
# inputs, round after round with a new seed each, for MINUTES minutes (default 10):
#
#     bash scripts/fuzz.sh 60
#
# CI runs the same harnesses briefly (tests/fuzz.rs: 256 cases per target; the CLI's
# crates/graspq-cli/tests/cli/fuzz.rs: 24 inputs per command) from a fixed seed. A finding stops
# the run with the failing input; proptest keeps it in tests/fuzz.proptest-regressions, which is
# committed so that every later run tries it first.
#
# Each round also runs the distance's property tests over degenerate families (two contacts,
# coplanar, soft fingers with frictionless contacts, contacts on a line, coaxial jaws, boundary
# grasps) in random frames and units with DEGENERATE_CASES cases per property (CI: 24); one such
# run found a boundary grasp that W_c^M called force closure.
set -euo pipefail
cd "$(dirname "$0")/.."
minutes="${1:-10}"
cases="${FUZZ_CASES:-20000}"
cli_cases="${FUZZ_CLI_CASES:-300}"
degenerate_cases="${DEGENERATE_CASES:-1500}"
export CARGO_TERM_COLOR=never
cargo build --release --locked --tests -p graspq -p graspq-cli
end=$((SECONDS + 60 * minutes))
round=0
total=0
while [ "$SECONDS" -lt "$end" ]; do
    seed=$((RANDOM * 32768 + RANDOM))
    echo "== round $round, seed $seed"
    FUZZ_CASES="$cases" PROPTEST_RNG_SEED="$seed" \
        cargo test --release --locked -q --test fuzz
    FUZZ_CASES="$cli_cases" FUZZ_SEED="$seed" \
        cargo test --release --locked -q -p graspq-cli --test cli fuzz::
    PROPTEST_CASES="$degenerate_cases" PROPTEST_RNG_SEED="$seed" \
        cargo test --release --locked -q --test wrench degenerate::
    round=$((round + 1))
    total=$((total + 8 * cases + 6 * (cli_cases + 2) + 8 * degenerate_cases))
done
echo "== $round rounds, about $total inputs, in $SECONDS s: no finding"
