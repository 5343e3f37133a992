#!/usr/bin/env bash
# samples/grm/run.sh — solves the three joint variants of the GRM and compares them: time histories of
# displacement, velocity and acceleration of the tip (point 8) and of the free joint (4), as merged
# tables (CSV) and plots (SVG) in OUT (default samples/grm/results).
#   bash samples/grm/run.sh [OUT]        RODFORGE=path/to/rodforge to use another build
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:-${here}/results}"
rodforge="${RODFORGE:-${here}/../../build/cli/rodforge}"
[[ -x "${rodforge}" ]] || { echo "rodforge not found at ${rodforge}: build it first (bash scripts/run-sample.sh)" >&2; exit 2; }
mkdir -p "${out}"

variants=(rigid_joints flexible_joints flexible_damped_joints)
labels=("rigid" "flexible" "flexible damped")
for v in "${variants[@]}"; do
  "${rodforge}" solve "${here}/grm_${v}.yaml" -o "${out}/${v}" --quiet > "${out}/${v}.log" 2>&1 ||
    { echo "grm_${v}.yaml failed, see ${out}/${v}.log" >&2; exit 1; }
done

# compare NAME TABLE WHERE Y YLABEL: one plot and one merged table over the three variants
compare() {
  local name="$1" table="$2" where="$3" y="$4" ylabel="$5" series=()
  for i in "${!variants[@]}"; do series+=(-s "${labels[$i]}=${out}/${variants[$i]}/tables/${table}"); done
  "${rodforge}" plot "${out}/${name}.svg" --csv "${out}/${name}.csv" "${series[@]}" -w "${where}" -y "${y}" \
    --title "GRM: ${name//_/ }" --x-label "t [s]" --y-label "${ylabel}"
}
compare tip_displacement points.csv point=tip_c.end '|ux,uy,uz|' '|u| of point 8 [m]'
compare tip_velocity points.csv point=tip_c.end '|vx,vy,vz|' '|v| of point 8 [m/s]'
compare tip_acceleration points.csv point=tip_c.end '|ax,ay,az|' '|a| of point 8 [m/s^2]'
compare joint4_angle joints.csv joint=j4 q 'q4 [rad]'
compare joint4_rate joints.csv joint=j4 q_dot "q4' [rad/s]"
compare joint4_acceleration joints.csv joint=j4 q_ddot "q4'' [rad/s^2]"
echo "GRM comparison: ${out}/{tip,joint4}_*.svg and .csv"
