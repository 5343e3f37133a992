#!/usr/bin/env bash
# Installs every Debian 12 ("bookworm") package rodforge needs to build and test.
#
# Idempotent and quick: each package is checked with dpkg-query, and apt-get runs
# only when something is missing. Runs as root directly, or as a normal user
# through sudo.
#
# Usage: bash scripts/setup.sh           what building and running rodforge needs
#        bash scripts/setup.sh --tests   and what the tests start besides (scripts/run-tests.sh)
set -euo pipefail

# The one list of build/test dependencies. Add new ones here.
PACKAGES=(
  build-essential
  g++
  cmake
  ninja-build
  git
  pkg-config
  libeigen3-dev
  libyaml-cpp-dev
  libcli11-dev
  nlohmann-json3-dev
  libassimp-dev
  libcgal-dev
  libsuitesparse-dev
  libspectra-dev
  libfmt-dev
  libspdlog-dev
  libocct-data-exchange-dev
  libocct-modeling-algorithms-dev
  libocct-modeling-data-dev
  libocct-foundation-dev
  libocct-ocaf-dev
  libocct-visualization-dev
  libtbb-dev
  liburdfdom-dev
  libmuparser-dev
  librsvg2-dev
  zlib1g-dev
  pybind11-dev     # the Python module (python/)
  python3-dev
  python3-numpy
)

# What only the tests, benchmarks and fuzzing need: GoogleTest, LAPACK (the reference of the band LU's test),
# Google Benchmark and /usr/bin/time (peak memory), clang (the libFuzzer targets), VTK's Python module and libpng
# (outputs read back), and a real Slurm cluster that tests/study/slurm_cluster.sh starts on this machine
# (slurmctld, slurmd, the clients, munge; ss from iproute2 finds free ports, pkill from procps), and pytest for
# the Python module's tests.
TEST_PACKAGES=(
  libgtest-dev
  libgmock-dev
  liblapack-dev
  libbenchmark-dev
  time
  clang
  python3-vtk9
  libpng-dev
  slurmctld
  slurmd
  slurm-client
  munge
  iproute2
  procps
  python3-pytest   # the Python module's tests (tests/python/)
)
if [[ "${1:-}" == "--tests" ]]; then
  PACKAGES+=("${TEST_PACKAGES[@]}")
elif [[ -n "${1:-}" ]]; then
  printf '[setup] ERROR: unknown option %s (usage: bash scripts/setup.sh [--tests])\n' "$1" >&2
  exit 2
fi

log() { printf '[setup] %s\n' "$*"; }
die() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  die "dpkg-query/apt-get not found: this script supports Debian 12 (bookworm) only."
fi

is_installed() {
  local status
  status="$(dpkg-query -W -f='${Status}\n' "$1" 2>/dev/null)" || return 1
  grep -q '^install ok installed$' <<<"${status}"
}


# Node.js tools the exporter tests read outputs with (tools/package.json: the Khronos glTF validator).
# Quick and idempotent: npm runs only when tools/node_modules lacks a package.
install_node_tools() {
  local tools
  tools="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tools"
  [[ -f "${tools}/package.json" ]] || return 0
  if [[ -f "${tools}/node_modules/gltf-validator/package.json" && -f "${tools}/node_modules/ajv/package.json" &&
        -f "${tools}/node_modules/yaml/package.json" ]]; then
    log "node tools already installed."
    return 0
  fi
  if ! command -v npm >/dev/null 2>&1; then
    log "npm not found: apt-get install nodejs npm"
    local sudo_cmd=()
    ((EUID == 0)) || sudo_cmd=(sudo)
    "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 install -y \
      --no-install-recommends nodejs npm || die "apt-get install nodejs npm failed"
  fi
  log "npm ci in tools/"
  (cd "${tools}" && npm ci --no-audit --no-fund --loglevel=error) || die "npm ci in ${tools} failed"
}

missing=()
for pkg in "${PACKAGES[@]}"; do
  is_installed "${pkg}" || missing+=("${pkg}")
done

if ((${#missing[@]} == 0)); then
  log "all ${#PACKAGES[@]} packages already installed."
  install_node_tools
  exit 0
fi

log "missing packages: ${missing[*]}"

if ((EUID == 0)); then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
  log "not root: using sudo for apt-get."
else
  die "need root to install: ${missing[*]}. Run this script as root, install sudo, or run: apt-get install ${missing[*]}"
fi

apt_opts=(-o DPkg::Lock::Timeout=300)
export DEBIAN_FRONTEND=noninteractive

log "apt-get update"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get "${apt_opts[@]}" update \
  || die "apt-get update failed (check network access and /etc/apt/sources.list*)."

log "apt-get install ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get "${apt_opts[@]}" install -y \
  --no-install-recommends "${missing[@]}" \
  || die "apt-get install failed for: ${missing[*]}"

still_missing=()
for pkg in "${missing[@]}"; do
  is_installed "${pkg}" || still_missing+=("${pkg}")
done
((${#still_missing[@]} == 0)) || die "still not installed after apt-get: ${still_missing[*]}"

log "installed ${#missing[@]} package(s); all ${#PACKAGES[@]} present."
install_node_tools
