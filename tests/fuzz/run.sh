#!/usr/bin/env bash
# Builds the "fuzz" preset and runs each fuzz target for a bounded time on a copy of its
# committed corpus, with its dictionary. Fails (exit 1) on any crash, leak, timeout (an input
# taking over 5 s) or out-of-memory (2 GiB); the inputs at fault are kept in the printed
# folder. Prints the executions per target.
#
#   tests/fuzz/run.sh [SECONDS] [TARGET...]    (default: 60 s each, every target)
#
# FEINT_FUZZ_JOBS (default 2) limits the build's parallel jobs.
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds=${1:-60}
shift || true
all=(FuzzClientMessage FuzzServerMessage FuzzPoseSnapshot FuzzScene FuzzMotionLibrary FuzzBvh)
targets=("$@")
((${#targets[@]})) || targets=("${all[@]}")

dict_of() {
    case "$1" in
        FuzzPoseSnapshot) echo "" ;;
        FuzzBvh) echo tests/fuzz/dict/bvh.dict ;;
        *) echo tests/fuzz/dict/json.dict ;;
    esac
}

for t in "${targets[@]}"; do
    [ -d "tests/fuzz/corpus/$t" ] || { echo "run.sh: unknown target $t (known: ${all[*]})" >&2; exit 2; }
done

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "${FEINT_FUZZ_JOBS:-2}" --target "${targets[@]}"

work=$(mktemp -d "${TMPDIR:-/tmp}/feint-fuzz.XXXXXX")
echo "run.sh: corpora, logs and any crashing inputs under $work"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

failed=()
summary=()
for t in "${targets[@]}"; do
    mkdir -p "$work/$t/corpus" "$work/$t/artifacts"
    cp "tests/fuzz/corpus/$t"/* "$work/$t/corpus/"
    args=(-max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -malloc_limit_mb=2048
          -max_len=16384 -print_final_stats=1 -artifact_prefix="$work/$t/artifacts/")
    dict=$(dict_of "$t")
    [ -z "$dict" ] || args+=(-dict="$dict")
    echo "run.sh: $t for ${seconds}s"
    status=0
    "build/fuzz/bin/$t" "${args[@]}" "$work/$t/corpus" >"$work/$t/log" 2>&1 || status=$?
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$t/log" | tail -1)
    findings=$(find "$work/$t/artifacts" -type f | wc -l)
    if ((status != 0 || findings > 0)); then
        failed+=("$t")
        echo "run.sh: $t FAILED (exit $status); last lines of $work/$t/log:" >&2
        tail -40 "$work/$t/log" >&2
        find "$work/$t/artifacts" -type f >&2
    fi
    summary+=("$(printf '%-20s %12s executions  exit %d  findings %d' "$t" "${execs:-?}" "$status" "$findings")")
done

echo
echo "run.sh: ${seconds}s per target"
printf '%s\n' "${summary[@]}"
if ((${#failed[@]})); then
    echo "run.sh: FAILED: ${failed[*]} (inputs in $work)" >&2
    exit 1
fi
echo "run.sh: no finding"
