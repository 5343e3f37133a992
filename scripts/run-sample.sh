#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a solved sample:
# installs missing packages, builds rodforge (Release, build/), and solves the
# bundled cantilever benchmark into out/cantilever_tip_load/.
#
# Usage: bash scripts/run-sample.sh        (JOBS=N to change build parallelism; default 2)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${ROOT}"

JOBS="${JOBS:-2}"
[[ "${JOBS}" =~ ^[1-9][0-9]*$ ]] || { echo "JOBS must be a positive integer (got '${JOBS}')" >&2; exit 2; }

SAMPLE="samples/soft_finger/project.yaml"   # CAD (finger.stl) to results in one command
OUT="out/soft_finger"
BUILD="build"

banner() { printf '\n==== %s ====\n' "$*"; }
die() { printf 'run-sample: ERROR: %s\n' "$*" >&2; exit 1; }

check_generator() {  # an existing tree made with another generator cannot be reused
  local cache="$1/CMakeCache.txt" gen
  [[ -f "${cache}" ]] || return 0
  gen="$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "${cache}")"
  [[ -z "${gen}" || "${gen}" == "Ninja" ]] \
    || die "$1/ was configured with the '${gen}' generator, not Ninja; remove $1/ and rerun."
}

banner "setup: Debian packages"
bash "${ROOT}/scripts/setup.sh"

banner "configure: ${BUILD}/ (Release)"
check_generator "${BUILD}"
# A fresh build: batched units; the program only, so without the test and benchmark packages (run-tests.sh adds them).
cmake -S . -B "${BUILD}" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRODFORGE_UNITY_BUILD=ON \
  -DRODFORGE_BUILD_TESTS=OFF -DRODFORGE_BUILD_BENCH=OFF

banner "build: ${BUILD}/ (-j${JOBS})"
cmake --build "${BUILD}" --target rodforge -j"${JOBS}"   # the program only; run-tests.sh builds the rest

[[ -x "${BUILD}/cli/rodforge" ]] || die "${BUILD}/cli/rodforge was not built."
[[ -f "${SAMPLE}" ]] || die "sample project ${SAMPLE} not found."

banner "run: ${SAMPLE}"
mkdir -p out
"${BUILD}/cli/rodforge" run "${SAMPLE}" -o "${OUT}"

for f in summary.json tables/nodes.csv tables/points.csv model/model.yaml report.html; do
  [[ -f "${OUT}/${f}" ]] || die "expected result ${OUT}/${f} was not written."
done

banner "done"
echo "Results are in ${ROOT}/${OUT}/"
echo "  summary:     ${ROOT}/${OUT}/summary.json"
echo "  tip:         ${ROOT}/${OUT}/tables/points.csv (the finger tip at every load step)"
echo "  model:       ${ROOT}/${OUT}/model/model.yaml (the project resolved: beam stations, loads)"
echo "  report:      ${ROOT}/${OUT}/report.html"
echo "(see docs/outputs.md for the meaning of every file and column)"
