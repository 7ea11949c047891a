#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz for a bounded time each, from the
# committed seed corpus, and prints the executions of each.
#   bash scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]
# BUILD_DIR: a build of the asan or fuzz preset (build/asan in CI); TARGET:
# fuzz_case_parser, fuzz_run_reader, fuzz_stl_reader. Targets run two at a
# time (one core each; CI has two), in the order given, each for SECONDS.
# Default: all three, the first two at once for SECONDS, then the STL reader
# for SECONDS/2 (fast: small inputs), so CI's 60 s take about 90 s of wall
# time rather than 120. Seed 1, so a run repeats
# the previous one's inputs up to where it stops. New inputs go to a scratch
# corpus (BUILD_DIR/fuzz/TARGET/corpus, kept between runs: pass it to the next
# run to go on from there), never into tests/fuzz/corpus. A crash, a sanitizer
# report, a leak, a slow input (over 10 s) or over 2 GB of memory stops the
# target and fails the script; the input is in BUILD_DIR/fuzz/TARGET/ (crash-*,
# leak-*, timeout-*, oom-*): commit it as a regression test (docs/reliability.md).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ $# -lt 2 ]]; then
  echo "usage: bash scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]" >&2
  exit 1
fi
BUILD="$(cd "$1" && pwd)"
SECONDS_EACH="$2"
shift 2
TARGETS=("$@")
declare -A SECS=()  # each target's seconds
if ((${#TARGETS[@]})); then
  for t in "${TARGETS[@]}"; do SECS[$t]="$SECONDS_EACH"; done
else
  TARGETS=(fuzz_case_parser fuzz_run_reader fuzz_stl_reader)
  SECS=([fuzz_case_parser]="$SECONDS_EACH" [fuzz_run_reader]="$SECONDS_EACH"
        [fuzz_stl_reader]="$(( (SECONDS_EACH + 1) / 2 ))")
fi

# LeakSanitizer: HDF5 1.10.8's own leaks on damaged object headers are
# suppressed (tests/fuzz/lsan.supp; matching them needs the slow unwinder).
# malloc of an impossible size (HDF5 trusting a damaged length) returns NULL
# as glibc's does, rather than stopping the fuzzer; operator new still stops
# it (ASan reports out of memory), and so does any malloc over 2 GB (libFuzzer).
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}fast_unwind_on_malloc=0:allocator_may_return_null=1"
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$ROOT/tests/fuzz/lsan.supp:print_suppressions=0"

# Each target's executable, seed corpus and work folder.
exe_of() { echo "$BUILD/tests/fuzz/$1"; }
seeds_of() { echo "$ROOT/tests/fuzz/corpus/$1"; }
work_of() { echo "$BUILD/fuzz/$1"; }

# Every target built and seeded before any starts.
for t in "${TARGETS[@]}"; do
  exe="$(exe_of "$t")"
  seeds="$(seeds_of "$t")"
  [[ -x "$exe" ]] || { echo "fuzz: $exe not built (cmake --build --preset fuzz)" >&2; exit 1; }
  [[ -d "$seeds" ]] || { echo "fuzz: no seed corpus $seeds" >&2; exit 1; }
done
declare -A PIDS=()
start() {
  local t="$1" work
  work="$(work_of "$t")"
  mkdir -p "$work/corpus"
  "$(exe_of "$t")" -seed=1 -max_total_time="${SECS[$t]}" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" "$(seeds_of "$t")" \
    >"$work/fuzz.log" 2>&1 &
  PIDS[$t]=$!
}
declare -A RCS=()
# Two at a time: start a wave, wait for it, then the next
for ((i = 0; i < ${#TARGETS[@]}; i += 2)); do
  wave=("${TARGETS[@]:i:2}")
  for t in "${wave[@]}"; do start "$t"; done
  for t in "${wave[@]}"; do
    rc=0
    wait "${PIDS[$t]}" || rc=$?
    RCS[$t]=$rc
  done
done

status=0
for t in "${TARGETS[@]}"; do
  work="$(work_of "$t")"
  seeds="$(seeds_of "$t")"
  log="$work/fuzz.log"
  rc="${RCS[$t]}"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  inputs="$(find "$work/corpus" -type f | wc -l)"
  if [[ $rc -eq 0 ]]; then
    printf 'fuzz: %-17s %8s executions in %s s (%s/s), %s seeds, %s new inputs, no findings\n' \
      "$t" "${execs:-?}" "${SECS[$t]}" "${rate:-?}" "$(find "$seeds" -type f | wc -l)" "$inputs"
  else
    status=1
    echo "fuzz: $t FAILED (exit $rc) after ${execs:-?} executions; the input: $(ls "$work" | grep -E '^(crash|leak|timeout|oom|slow-unit)-' | sed "s|^|$work/|" | tr '\n' ' ')"
    echo "--- last 60 lines of $log"
    tail -n 60 "$log"
  fi
done
exit $status
