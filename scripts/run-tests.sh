#!/usr/bin/env bash
# shellcheck disable=SC2317  # helpers are invoked indirectly via run_phase "$@"
# One command from a fresh Debian 12 machine to every test run:
#   1. installs missing Debian packages (scripts/setup.sh --tests: with what the tests start, such as Slurm)
#   2. builds Release in build/ (tests + benchmarks; a unity build, as the sanitizer tree) and runs ctest there
#   3. builds RelWithDebInfo (-O2, line tables) with ASan+UBSan in build-asan/ and runs ctest there; the CGAL
#      skeleton unit and the STEP module are linked from build/ when it built (docs/benchmarks.md, CI time)
#   4. builds the libFuzzer targets with clang in build-fuzz/ and runs the mesh import for FUZZ_SECONDS and the
#      model, project, URDF, profile-table and study readers for a fifth of it each (fuzz/run-fuzz.sh; a crash, a
#      hang or an out-of-memory fails the run)
# Every phase runs even if an earlier test phase failed (a failed build skips
# only its own tests); the script exits nonzero if anything failed.
#
# Usage: bash scripts/run-tests.sh
#   JOBS=N           build and ctest parallelism (default 2)
#   CTEST_TIMEOUT=S  per-test timeout in seconds (default 600)
#   FUZZ_SECONDS=S   fuzzing time (default 50; 0 skips the phase)
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${ROOT}" || exit 1

JOBS="${JOBS:-2}"
CTEST_TIMEOUT="${CTEST_TIMEOUT:-600}"
FUZZ_SECONDS="${FUZZ_SECONDS:-50}"
[[ "${JOBS}" =~ ^[1-9][0-9]*$ ]] || { echo "JOBS must be a positive integer (got '${JOBS}')" >&2; exit 2; }
[[ "${CTEST_TIMEOUT}" =~ ^[1-9][0-9]*$ ]] || { echo "CTEST_TIMEOUT must be a positive integer (got '${CTEST_TIMEOUT}')" >&2; exit 2; }
[[ "${FUZZ_SECONDS}" =~ ^[0-9]+$ ]] || { echo "FUZZ_SECONDS must be a whole number (got '${FUZZ_SECONDS}')" >&2; exit 2; }

LOGDIR="$(mktemp -d "${TMPDIR:-/tmp}/rodforge-tests.XXXXXX")"
trap 'rm -rf -- "${LOGDIR}"' EXIT

START=${SECONDS}
RESULTS=()      # "phase: OK|FAILED|SKIPPED (Ns)"
FAILED=0
TESTS_PASSED=0
TESTS_FAILED=0

banner() { printf '\n======== [%s] %s ========\n' "$(date +%H:%M:%S)" "$*"; }

# run_phase NAME CMD...: runs CMD, records the outcome; returns CMD's status.
run_phase() {
  local name="$1" t0=${SECONDS} rc=0
  shift
  banner "${name}"
  "$@" || rc=$?
  if ((rc == 0)); then
    RESULTS+=("${name}: OK ($((SECONDS - t0))s)")
  else
    RESULTS+=("${name}: FAILED, exit ${rc} ($((SECONDS - t0))s)")
    FAILED=1
  fi
  return "${rc}"
}

skip_phase() {
  banner "$1 (skipped: $2)"
  RESULTS+=("$1: SKIPPED ($2)")
  FAILED=1
}

check_generator() {  # an existing tree made with another generator cannot be reused
  local cache="$1/CMakeCache.txt" gen
  [[ -f "${cache}" ]] || return 0
  gen="$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "${cache}")"
  if [[ -n "${gen}" && "${gen}" != "Ninja" ]]; then
    echo "ERROR: $1/ was configured with the '${gen}' generator, not Ninja; remove $1/ and rerun." >&2
    return 1
  fi
}

configure_and_build() {  # DIR CMAKE_ARGS...; unity builds: batched units compile a fresh tree faster
  local dir="$1"
  shift
  check_generator "${dir}" &&
    cmake -S . -B "${dir}" -G Ninja -DRODFORGE_UNITY_BUILD=ON "$@" &&
    cmake --build "${dir}" -j"${JOBS}"
}

# run_ctest DIR [ENV=VALUE...]: runs the tree's tests and adds to the totals.
run_ctest() {
  local dir="$1" log="${LOGDIR}/ctest-${1//\//_}.log" rc=0 line total failed
  shift
  env "$@" ctest --test-dir "${dir}" --output-on-failure --no-tests=error \
    --timeout "${CTEST_TIMEOUT}" -j"${JOBS}" 2>&1 | tee "${log}" || rc=$?
  line="$(grep -E '[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "${log}" | tail -n 1)"
  if [[ "${line}" =~ ([0-9]+)\ tests?\ failed\ out\ of\ ([0-9]+) ]]; then
    failed=${BASH_REMATCH[1]}
    total=${BASH_REMATCH[2]}
    TESTS_FAILED=$((TESTS_FAILED + failed))
    TESTS_PASSED=$((TESTS_PASSED + total - failed))
  fi
  return "${rc}"
}

run_phase "setup: Debian packages" bash "${ROOT}/scripts/setup.sh" --tests || {
  printf '\nrun-tests: FAILED (setup could not install the dependencies)\n' >&2
  exit 1
}

REUSE_FROM=""   # build/, once it has built: the sanitizer build links its heaviest units
if run_phase "build: Release (build/)" configure_and_build build \
    -DCMAKE_BUILD_TYPE=Release -DRODFORGE_SANITIZE=OFF -DRODFORGE_REUSE_HEAVY_UNITS_FROM= \
    -DRODFORGE_BUILD_TESTS=ON -DRODFORGE_BUILD_BENCH=ON; then
  REUSE_FROM="${ROOT}/build"
  run_phase "test: Release (build/)" run_ctest build
else
  skip_phase "test: Release (build/)" "build failed"
fi

# -g1: line tables are all the sanitizers' reports need, and full debug information makes every unit and
# link slower. Without a built Release tree everything is compiled here.
if run_phase "build: ASan+UBSan RelWithDebInfo (build-asan/)" configure_and_build build-asan \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
    -DRODFORGE_SANITIZE=ON -DRODFORGE_REUSE_HEAVY_UNITS_FROM="${REUSE_FROM}" \
    -DRODFORGE_BUILD_TESTS=ON -DRODFORGE_BUILD_BENCH=OFF; then
  run_phase "test: ASan+UBSan (build-asan/)" run_ctest build-asan \
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  skip_phase "test: ASan+UBSan (build-asan/)" "build failed"
fi

if ((FUZZ_SECONDS > 0)); then
  run_phase "fuzz: mesh import ${FUZZ_SECONDS}s, text readers (build-fuzz/)" \
    env JOBS="${JOBS}" bash "${ROOT}/fuzz/run-fuzz.sh" "${FUZZ_SECONDS}"
else
  banner "fuzz (skipped: FUZZ_SECONDS=0)"
  RESULTS+=("fuzz: SKIPPED (FUZZ_SECONDS=0)")
fi

banner "summary ($((SECONDS - START))s total)"
for r in "${RESULTS[@]}"; do
  echo "  ${r}"
done
if ((FAILED)); then
  echo "run-tests: FAILED"
else
  echo "run-tests: ALL PHASES PASSED"
fi
echo "tests: ${TESTS_PASSED} passed, ${TESTS_FAILED} failed"
exit "${FAILED}"
