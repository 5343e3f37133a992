#!/usr/bin/env bash
# tests/simulation/installed_package_test.sh — the installed CMake package as a user meets it: the build tree
# installed into a fresh prefix, samples/library configured against it by find_package(rodforge), built, and run
# on a shipped model, once stepping in memory and once writing the CLI's outputs.
# Usage: installed_package_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
source="$2"
work="$(mktemp -d "${TMPDIR:-/tmp}/rodforge_installed_package.XXXXXX")"
trap 'rm -rf -- "${work}"' EXIT

cmake --install "${build}" --prefix "${work}/prefix" > "${work}/install.log"
test -f "${work}/prefix/include/rodforge/simulation.hpp"
test -f "${work}/prefix/include/rodforge/document.hpp"  # included by simulation.hpp
test -f "${work}/prefix/lib/cmake/rodforge/rodforgeConfig.cmake"
test -f "${work}/prefix/lib/librodforge_png.so"  # the PNG plots' renderer, loaded from next to the library

cmake -S "${source}/samples/library" -B "${work}/sample" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="${work}/prefix" > "${work}/configure.log"
cmake --build "${work}/sample" > "${work}/build.log"

model="${source}/samples/dynamics/flexible_pendulum_joint.yaml"
line="$(LD_LIBRARY_PATH="${work}/prefix/lib" "${work}/sample/pendulum_controller" "${model}")"
echo "${line}"
[[ "${line}" =~ ^t\ =\ 2\.000\ s:\ shoulder\ at\ -?[0-9]+\.[0-9]+\ rad ]] || { echo "unexpected output" >&2; exit 1; }

LD_LIBRARY_PATH="${work}/prefix/lib" "${work}/sample/pendulum_controller" "${model}" "${work}/out"
grep -q '"status": "converged"' "${work}/out/summary.json" || { cat "${work}/out/summary.json" >&2; exit 1; }
test -s "${work}/out/tables/joints.csv"
echo "installed package: OK"
