#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/) and runs each for a bounded time: the mesh import for
# SECONDS, then the model-file loader, the project file's parameters and expressions, the URDF reader, the
# profile-table reader and the study-file reader for a fifth of it each (at least 10 s). Exits nonzero when one
# finds a crash, a hang (an input running longer than FUZZ_TIMEOUT seconds) or an out-of-memory.
# Usage: fuzz/run-fuzz.sh [SECONDS=60]   (JOBS=N: build parallelism, default 2)
# Seeds: fuzz/corpus/ (committed: a tetrahedron in every format the mesh target hints at, and past finds), the
# project's samples and the test data; new inputs go to build-fuzz/fuzz-corpus/ and build-fuzz/corpus-*/,
# findings to build-fuzz/fuzz-artifacts/, each fuzzer's log to build-fuzz/NAME.log.
# Leak detection is off by default: assimp 5.2.5 leaks on malformed glTF (found in the first minute), which is
# not ours to fix; pass -detect_leaks=1 to see them.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
build="${here}/build-fuzz"
# No target reads STEP (kHints in fuzz_mesh_import.cpp), so OpenCASCADE's module is not built here.
# -g1: line tables are all a sanitizer's report needs, and compile faster than full debug information.
cmake -S "${here}" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DRODFORGE_FUZZ=ON -DRODFORGE_BUILD_TESTS=OFF -DRODFORGE_BUILD_BENCH=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_OpenCASCADE=ON >/dev/null
targets=(fuzz_mesh_import fuzz_model_file fuzz_project_file fuzz_urdf fuzz_profile_csv fuzz_study_file)
ninja -C "${build}" -j"${JOBS:-2}" "${targets[@]}"
mkdir -p "${build}/fuzz-artifacts"
artifacts_before=$(ls "${build}/fuzz-artifacts" | wc -l)

# run_target NAME SECONDS CORPUS_DIR [more corpus dirs]: a crash, a hang or an out-of-memory fails the run.
run_target() {
  local name="$1" secs="$2" corpus="$3" log="${build}/${1}.log" rc=0
  shift 3
  "${build}/fuzz/${name}" "${corpus}" "$@" -max_total_time="${secs}" -timeout="${FUZZ_TIMEOUT:-15}" \
    -rss_limit_mb=2048 -detect_leaks=0 -print_final_stats=1 -artifact_prefix="${build}/fuzz-artifacts/${name}-" \
    >"${log}" 2>&1 || rc=$?
  if ((rc != 0)); then
    tail -n 80 "${log}"
    echo "fuzz: ${name} FAILED (exit ${rc}); the input is in ${build}/fuzz-artifacts/, the whole log in ${log}" >&2
    exit "${rc}"
  fi
  grep -E '^(Done|stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb)' "${log}" || true
  echo "fuzz: ${name}: no crash, hang or out-of-memory in ${secs} s ($(ls "${corpus}" | wc -l) inputs in the corpus)"
}

# Mesh import. Seed: one byte of format hint (0 = detect) followed by a sample file.
corpus="${build}/fuzz-corpus"
mkdir -p "${corpus}"
for f in "${here}"/samples/import/*.glb "${here}"/tests/importer/data/*; do
  [ -f "$f" ] || continue
  { printf '\x00'; cat "$f"; } > "${corpus}/seed_$(basename "$f")"
done
run_target fuzz_mesh_import "${seconds}" "${corpus}" "${here}/fuzz/corpus"

# The text readers, each for a fifth of that time (at least 10 s), seeded from the samples.
text_seconds=$((seconds / 5 > 10 ? seconds / 5 : 10))
mkdir -p "${build}/corpus-model" "${build}/corpus-project" "${build}/corpus-urdf" "${build}/corpus-profile" \
  "${build}/corpus-study"
for f in "${here}"/samples/*/*.yaml "${here}"/samples/*/*/*.yaml; do
  [ -f "$f" ] || continue
  seed="seed_$(echo "${f#"${here}"/samples/}" | tr '/' '_')"
  cp "$f" "${build}/corpus-model/${seed}"
  cp "$f" "${build}/corpus-project/${seed}"
done
for f in "${here}"/samples/studies/*_study.yaml; do cp "$f" "${build}/corpus-study/seed_$(basename "$f")"; done
for f in "${here}"/samples/*/*.urdf; do cp "$f" "${build}/corpus-urdf/seed_$(basename "$f")"; done
printf '\x00time,value\n0,0\n0.5,1\n1,0.25\n' > "${build}/corpus-profile/seed_table"
printf '\x02# spline knots\n0;0\n0.25;0.5\n0.5;1\n1;1\n' > "${build}/corpus-profile/seed_spline"
run_target fuzz_model_file "${text_seconds}" "${build}/corpus-model"
run_target fuzz_project_file "${text_seconds}" "${build}/corpus-project"
run_target fuzz_urdf "${text_seconds}" "${build}/corpus-urdf"
run_target fuzz_profile_csv "${text_seconds}" "${build}/corpus-profile"
run_target fuzz_study_file "${text_seconds}" "${build}/corpus-study"

# A sanitizer report in a reader child (importer/read_in_child) writes an artifact without stopping this process.
# A report whose first frame below the sanitizer's interceptors (memcpy, malloc...) and the C and C++ runtimes is in
# libassimp is assimp's (an out-of-memory on an OFF header that claims 10^19 vertices, an overflow in one of its
# readers): the child dies, and the program reports a failed read of that file, as it does for assimp's leaks. Those
# are listed, not failed on. A report from our code (statically linked into the fuzzer) fails the run.
# classify_reports LOG...: prints "assimp" or "ours" and the deciding frame, one line per report.
classify_reports() {
  awk '
    /^==[0-9]+==ERROR: / { if (open) print "ours", "(no frame found)"; open = 1; next }
    open && /^ *#[0-9]+ 0x[0-9a-f]+ in / {
      frame = $0
      if (frame ~ / in (__interceptor_|__asan_|__sanitizer_|__lsan_|operator new|operator delete|malloc|calloc|realloc|free)/) next
      if (frame ~ /\((\/[^ ]*\/)?(libc\.so|libstdc\+\+\.so|libgcc_s\.so|libm\.so)/) next
      sub(/^ */, "", frame)
      print (frame ~ /libassimp\.so/ ? "assimp" : "ours"), frame
      open = 0
    }
    END { if (open) print "ours", "(no frame found)" }
  ' "$@"
}
if (($(ls "${build}/fuzz-artifacts" | wc -l) > artifacts_before)); then
  verdicts=$(classify_reports "${build}"/*.log)
  if [ -n "${verdicts}" ] && ! grep -q '^ours' <<<"${verdicts}"; then
    echo "fuzz: note: $(wc -l <<<"${verdicts}") report(s) inside assimp in a reader child (not ours; the program" \
      "reports a failed read); inputs in ${build}/fuzz-artifacts/:"
    sort <<<"${verdicts}" | uniq -c | head -n 20
  else
    grep -hE -A14 'ERROR: AddressSanitizer|ERROR: UndefinedBehaviorSanitizer|runtime error: ' "${build}"/*.log | head -n 80
    echo "fuzz: reports by their first frame outside the sanitizer and the C/C++ runtimes:"
    sort <<<"${verdicts}" | uniq -c | head -n 20
    echo "fuzz: FAILED: new inputs in ${build}/fuzz-artifacts/ (a report in a child process);" \
      "the logs are ${build}/*.log" >&2
    exit 1
  fi
fi
