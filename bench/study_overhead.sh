#!/usr/bin/env bash
# bench/study_overhead.sh BUILD [N]: what `rodforge study` costs beyond its designs' runs.
# A study of N (default 100) soft-finger designs (walls of 2 mm, N pressures from 20 to 80 kPa) is timed three
# ways from fresh folders, each under /usr/bin/time -v:
#   singles  each design as its own `rodforge run --outputs csv` in turn (the sum of single runs)
#   -j 1     the study with one worker: (study - singles) / N is the study's own cost per design
#   -j 2     the study with two workers, against singles / 2 on this 2-core machine
# and a rerun of the -j 2 study, in which every design keeps its results (built again, not solved).
set -euo pipefail
BUILD="${1:-build}"
N="${2:-100}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RF="$(cd "${BUILD}" && pwd)/cli/rodforge"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/rodforge-study-bench.XXXXXX")"
trap 'rm -rf "${WORK}"' EXIT
cat > "${WORK}/study.yaml" <<YAML
title: soft finger, ${N} pressures
base: ${ROOT}/samples/studies/soft_finger_wall.yaml
set: {wall: 2}
designs:
  grid:
    pressure: {from: 20e3, to: 80e3, count: ${N}}
criteria:
  - {name: tip_angle, point: finger.end, quantity: rotation_angle, of: final, min: 0.4}
  - {name: peak_strain, beam: finger, quantity: axial_strain, of: max_abs, max: 0.04}
YAML
timed() {  # LABEL COMMAND...: wall seconds and peak memory of COMMAND
  local label="$1"; shift
  /usr/bin/time -v "$@" 2> "${WORK}/time.txt" > /dev/null || true
  local wall rss
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n=split($2,t,":"); s=0; for(i=1;i<=n;i++) s=s*60+t[i]; print s}' "${WORK}/time.txt")
  rss=$(awk -F': ' '/Maximum resident set size/ {print $2}' "${WORK}/time.txt")
  printf '%-28s %8.2f s   peak RSS %6d kB\n' "${label}" "${wall}" "${rss}"
  echo "${wall}" > "${WORK}/${label// /_}.wall"
}
awk -v n="${N}" 'BEGIN { for (i = 0; i < n; ++i) printf "%.17g\n", (n > 1) ? 20e3 + i * 60e3 / (n - 1) : 20e3 }' \
  > "${WORK}/pressures.txt"
singles() {  # SUBFOLDER [COUNT]
  local i=0 p
  while read -r p && ((i < ${2:-N})); do
    "${RF}" run "${ROOT}/samples/studies/soft_finger_wall.yaml" -o "${WORK}/$1/$i" --outputs csv -q \
      --set wall=2 --set "pressure=${p}" > /dev/null 2>&1
    i=$((i + 1))
  done < "${WORK}/pressures.txt"
}
export -f singles
export RF ROOT WORK N
singles warm-up 5  # the program and its libraries in the page cache before anything is timed
timed "singles" bash -c "singles single"
timed "study -j 1" "${RF}" study "${WORK}/study.yaml" -o "${WORK}/j1" -j 1 -q
timed "study -j 2" "${RF}" study "${WORK}/study.yaml" -o "${WORK}/j2" -j 2 -q
timed "study -j 2, results kept" "${RF}" study "${WORK}/study.yaml" -o "${WORK}/j2" -j 2 -q
awk -v s="$(cat "${WORK}/singles.wall")" -v j1="$(cat "${WORK}/study_-j_1.wall")" \
    -v j2="$(cat "${WORK}/study_-j_2.wall")" -v n="${N}" 'BEGIN {
  printf "study overhead per design (-j 1 - singles) / N: %.1f ms\n", (j1 - s) / n * 1000
  printf "-j 2 against singles / 2: %.3f (1.10 allowed)\n", j2 / (s / 2)
}'
