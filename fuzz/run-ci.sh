#!/usr/bin/env bash
# Runs every fuzz target for a bounded time and exits nonzero on a crash
# (a panic, an overflow, a sanitizer report, a timeout or an OOM). Prints
# one `fuzz: <target>: <n> executions ...` line per target (what
# `cargo xtask test` sums); libFuzzer's own output goes to
# fuzz/logs/<target>.log, and its tail to stderr on a failure.
#
#   fuzz/run-ci.sh [seconds per target]     (default 30, or $FUZZ_SECONDS)
#
# Needs a nightly toolchain (cargo-fuzz builds with -Z sanitizer flags) and
# installs cargo-fuzz from crates.io when it is missing. Crashing inputs
# land in fuzz/artifacts/<target>/; reproduce one with
#   cargo +nightly fuzz run -a <target> fuzz/artifacts/<target>/<file>
set -euo pipefail

seconds="${1:-${FUZZ_SECONDS:-30}}"
cd "$(dirname "$0")/.."

if ! cargo +nightly --version >/dev/null 2>&1; then
    echo "error: no nightly toolchain; install one with: rustup toolchain install nightly" >&2
    exit 2
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    cargo install cargo-fuzz --locked
fi

failed=()
mkdir -p fuzz/logs
for target in $(cargo +nightly fuzz list); do
    corpus="fuzz/corpus/$target"
    mkdir -p "$corpus"
    seeds=()
    [[ -d "fuzz/seeds/$target" ]] && seeds=("fuzz/seeds/$target")
    log="fuzz/logs/$target.log"
    # -a: debug assertions and overflow checks, so arithmetic overflow in
    # library code is a crash. -timeout: an input slower than 20 s is a hang.
    status=ok
    if ! cargo +nightly fuzz run -a "$target" "$corpus" "${seeds[@]}" -- \
        -max_total_time="$seconds" -timeout=20 -print_final_stats=1 >"$log" 2>&1; then
        failed+=("$target")
        status=CRASH
        tail -n 40 "$log" >&2
    fi
    final_stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -n 1; }
    echo "fuzz: $target: $(final_stat number_of_executed_units || true) executions in ${seconds} s" \
        "(libFuzzer, ASan); $(final_stat new_units_added) new units, corpus $(ls "$corpus" | wc -l); $status"
done

if ((${#failed[@]})); then
    echo "fuzz: crash in ${failed[*]} (inputs under fuzz/artifacts/)" >&2
    exit 1
fi
echo "fuzz: no crash in any target"
