#!/usr/bin/env bash
# Install dependencies, build the "ci" preset (RelWithDebInfo with assertions:
# -O2 -g, no NDEBUG; tests and benchmarks), then run every test not labelled
# "long": 2 at a time, 900 s per test, output shown on failure (CMakePresets.json).
# Then the robustness stages (docs/reliability.md), each in its own build folder:
#   - asan (build/asan, clang): the unit tests under AddressSanitizer + UBSan,
#     and each fuzz target over its seed corpus; the same build's libFuzzer
#     targets then fuzz for FLOTSAM_FUZZ_SECONDS each (default 60; seed 1;
#     the case parser and run reader at once, then the STL reader for half),
#   - tsan (build/tsan): the session/worker tests under ThreadSanitizer.
# FLOTSAM_SANITIZERS=0 leaves them out (the ci stages only).
# Extra arguments go to the main ctest run only, e.g.: bash scripts/test.sh -R sph
# The long validation runs: ctest --preset ci-long
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# Wall time of each stage, printed at the end
declare -a STAGE_TIMES=()
stage() {
  local name="$1"; shift
  local t0=$SECONDS
  echo "==> $name"
  "$@"
  STAGE_TIMES+=("$(printf '%-28s %5d s' "$name" $((SECONDS - t0)))")
}

# Two tests run at once on CI's two cores, each with an OpenMP team: waiting
# threads that spin steal the other test's core (docs/performance.md measured
# 10x slower runs under load), so they sleep instead unless told otherwise.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"

bash scripts/setup.sh
stage "ci: configure" cmake --preset ci
stage "ci: build" cmake --build --preset ci -j"$(nproc)"
stage "ci: tests" ctest --preset ci "$@"

if [[ "${FLOTSAM_SANITIZERS:-1}" != 0 ]]; then
  stage "asan: configure" cmake --preset asan
  stage "asan: build (+ fuzz targets)" cmake --build --preset asan -j"$(nproc)"
  stage "asan: unit tests, seeds" ctest --preset asan
  stage "fuzz: 3 targets" bash scripts/fuzz.sh build/asan "${FLOTSAM_FUZZ_SECONDS:-60}"
  stage "tsan: configure" cmake --preset tsan
  stage "tsan: build" cmake --build --preset tsan -j"$(nproc)"
  stage "tsan: session tests" ctest --preset tsan
fi

echo "==> stage times (wall)"
printf '  %s\n' "${STAGE_TIMES[@]}"
times
