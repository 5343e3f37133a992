#!/usr/bin/env bash
# Builds the mesh-import fuzzer with clang (build-fuzz/) and runs it for a bounded time; exits nonzero when it
# finds a crash, a hang (an input running longer than FUZZ_TIMEOUT seconds) or an out-of-memory.
# Usage: fuzz/run-fuzz.sh [SECONDS=60] [extra libFuzzer flags...]   (JOBS=N: build parallelism, default 2)
# Seeds: fuzz/corpus/ (committed: a tetrahedron in every format the target hints at, and past finds), the
# project's sample meshes and the test data; new inputs go to build-fuzz/fuzz-corpus/, findings to
# build-fuzz/fuzz-artifacts/, the fuzzer's log to build-fuzz/fuzz.log.
# Leak detection is off by default: assimp 5.2.5 leaks on malformed glTF (found in the first minute), which is
# not ours to fix; pass -detect_leaks=1 to see them.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
shift || true
build="${here}/build-fuzz"
# The fuzzer reads no STEP (kHints in fuzz_mesh_import.cpp), so OpenCASCADE's module is not built here.
cmake -S "${here}" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DRODFORGE_FUZZ=ON -DRODFORGE_BUILD_TESTS=OFF -DRODFORGE_BUILD_BENCH=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_OpenCASCADE=ON >/dev/null
ninja -C "${build}" -j"${JOBS:-2}" fuzz_mesh_import
corpus="${build}/fuzz-corpus"
mkdir -p "${corpus}" "${build}/fuzz-artifacts"
# Seed: one byte of format hint (0 = detect) followed by a sample file.
for f in "${here}"/samples/import/*.glb "${here}"/tests/importer/data/*; do
  [ -f "$f" ] || continue
  { printf '\x00'; cat "$f"; } > "${corpus}/seed_$(basename "$f")"
done
log="${build}/fuzz.log"
artifacts_before=$(ls "${build}/fuzz-artifacts" | wc -l)
rc=0
"${build}/fuzz/fuzz_mesh_import" "${corpus}" "${here}/fuzz/corpus" -max_total_time="${seconds}" \
  -timeout="${FUZZ_TIMEOUT:-15}" -rss_limit_mb=2048 -detect_leaks=0 -print_final_stats=1 \
  -artifact_prefix="${build}/fuzz-artifacts/" "$@" >"${log}" 2>&1 || rc=$?
if ((rc != 0)); then
  tail -n 80 "${log}"
  echo "fuzz: FAILED (exit ${rc}); the input is in ${build}/fuzz-artifacts/, the whole log in ${log}" >&2
  exit "${rc}"
fi
# A sanitizer report in a reader child (importer/read_in_child) writes an artifact without stopping this process.
if (($(ls "${build}/fuzz-artifacts" | wc -l) > artifacts_before)); then
  grep -E 'ERROR: |SUMMARY: ' "${log}" | head -n 20
  echo "fuzz: FAILED: new inputs in ${build}/fuzz-artifacts/ (a report in a child process); the log is ${log}" >&2
  exit 1
fi
grep -E '^(Done|stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb)' "${log}" || true
echo "fuzz: no crash, hang or out-of-memory in ${seconds} s ($(ls "${corpus}" | wc -l) inputs in the corpus)"
