#!/usr/bin/env bash
# Installs everything lander needs on Debian 12, as root. Idempotent and non-interactive:
# a second run only checks that the packages are present.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # simulation and rendering
  libmujoco-dev libqhull-dev libosmesa6-dev
  # autonomy
  libeigen3-dev libboost-dev libopencv-dev liboctomap-dev libompl-dev libnlopt-cxx-dev libnanoflann-dev
  # the operator's mesh (open3d's TSDF; brings libGL/libGLX but no libEGL, see autonomy/mapping/tsdf_map.h)
  libopen3d-dev
  # assets, configuration, command line
  libassimp-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the scenario loader's libFuzzer target (-DLANDER_FUZZ=ON with clang)
  clang libclang-rt-14-dev
  # Monte Carlo: shards across processes and hosts, the report rendered headless in its test,
  # JUnit XML written with tinyxml2 and checked against its schema with xmllint in the tests
  parallel chromium libtinyxml2-dev libxml2-utils
  # Monte Carlo on Slurm: `lander mc submit`, and the one-node cluster its test starts
  # (tests/slurm/one_node_cluster.sh runs munged, slurmctld and slurmd itself: no systemd)
  slurm-wlm slurmctld slurmd slurm-client munge iproute2
  # the plots of the episode page and of the batch report (SVG)
  gnuplot-nox
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages present"
fi

# the pages' browser tests drive Debian's chromium with playwright-core (tests/browser, pinned by
# its package-lock.json; it downloads no browser)
root=$(cd "$(dirname "$0")/.." && pwd)
if ! command -v npm >/dev/null; then
  echo "setup: installing nodejs npm"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nodejs npm
fi
if ! npm ls --prefix "$root/tests/browser" >/dev/null 2>&1; then
  echo "setup: npm ci in tests/browser"
  npm ci --prefix "$root/tests/browser" --no-audit --no-fund --loglevel=error
fi
