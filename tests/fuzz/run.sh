#!/usr/bin/env bash
# Builds the "fuzz" preset and runs each fuzz target for a bounded time on a copy of its
# committed corpus and its regression inputs, with its dictionary. Fails (exit 1) on any crash,
# sanitizer report, leak, timeout (an input taking over 20 s), out-of-memory (2 GiB) or a target
# that does not end within its time plus a grace period; the inputs at fault are kept in the
# printed folder. Prints the executions and executions per second of each target.
#
#   tests/fuzz/run.sh [SECONDS] [TARGET...]    (default: 60 s each, every target)
#
# FEINT_FUZZ_PARALLEL (default 1) targets run at once; FEINT_FUZZ_RUNS stops each target after
# that many executions if it gets there before SECONDS (a long run: FEINT_FUZZ_RUNS=10000000);
# FEINT_FUZZ_JOBS (default 2) limits the build's parallel jobs. The work folder is removed when
# nothing was found, unless FEINT_FUZZ_KEEP=1.
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds=${1:-60}
shift || true
all=(FuzzClientMessage FuzzServerMessage FuzzPoseSnapshot FuzzPoseStream FuzzContinuations FuzzRockets FuzzScene FuzzMotionLibrary FuzzBvh FuzzRoom)
targets=("$@")
((${#targets[@]})) || targets=("${all[@]}")
parallel=${FEINT_FUZZ_PARALLEL:-1}

[[ "$seconds" =~ ^[0-9]+$ ]] && ((seconds > 0)) || { echo "run.sh: SECONDS must be a positive integer" >&2; exit 2; }
[[ "$parallel" =~ ^[0-9]+$ ]] && ((parallel > 0)) || { echo "run.sh: FEINT_FUZZ_PARALLEL must be a positive integer" >&2; exit 2; }
[[ "${FEINT_FUZZ_RUNS:-1}" =~ ^[0-9]+$ ]] || { echo "run.sh: FEINT_FUZZ_RUNS must be a number" >&2; exit 2; }

dict_of() {
    case "$1" in
        FuzzPoseSnapshot | FuzzPoseStream | FuzzContinuations | FuzzRockets) echo "" ;;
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

# One target: its own copy of the seeds (and the regressions, so a fixed finding that comes
# back fails here too), its log, its artifacts folder, its exit status.
fuzz_one() {
    local t=$1 dir=$work/$1
    mkdir -p "$dir/corpus" "$dir/artifacts"
    cp "tests/fuzz/corpus/$t"/* "$dir/corpus/"
    if [ -d "tests/fuzz/regressions/$t" ]; then
        cp "tests/fuzz/regressions/$t"/* "$dir/corpus/"
    fi
    local args=(-max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=2048
                -max_len=16384 -print_final_stats=1 -artifact_prefix="$dir/artifacts/")
    local dict
    dict=$(dict_of "$t")
    [ -z "$dict" ] || args+=(-dict="$dict")
    [ -z "${FEINT_FUZZ_RUNS:-}" ] || args+=(-runs="$FEINT_FUZZ_RUNS")
    local status=0
    # libFuzzer stops itself after SECONDS; the outer limit catches a fuzzer that does not.
    timeout --kill-after=10 "$((seconds + 120))" \
        "build/fuzz/bin/$t" "${args[@]}" "$dir/corpus" >"$dir/log" 2>&1 || status=$?
    echo "$status" >"$dir/status"
}

echo "run.sh: ${targets[*]} for ${seconds}s each, $parallel at a time"
running=0
for t in "${targets[@]}"; do
    if ((running >= parallel)); then
        wait -n || true
        running=$((running - 1))
    fi
    fuzz_one "$t" &
    running=$((running + 1))
done
wait || true

failed=()
summary=()
for t in "${targets[@]}"; do
    dir=$work/$t
    status=$(cat "$dir/status" 2>/dev/null || echo 255)
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$dir/log" | tail -1)
    findings=$(find "$dir/artifacts" -type f | wc -l)
    if ((status != 0 || findings > 0)) || [ -z "$execs" ]; then
        failed+=("$t")
        echo "run.sh: $t FAILED (exit $status); last lines of $dir/log:" >&2
        tail -40 "$dir/log" >&2
        find "$dir/artifacts" -type f >&2
    fi
    summary+=("$(printf '%-20s %12s executions %8s exec/s  exit %d  findings %d' \
        "$t" "${execs:-?}" "${rate:-?}" "$status" "$findings")")
done

echo
echo "run.sh: ${seconds}s per target"
printf '%s\n' "${summary[@]}"
if ((${#failed[@]})); then
    echo "run.sh: FAILED: ${failed[*]} (inputs in $work)" >&2
    exit 1
fi
[ "${FEINT_FUZZ_KEEP:-0}" = 1 ] || rm -rf "$work"
echo "run.sh: no finding"
