#!/usr/bin/env bash
# Installs every Debian 12 package advol needs to build, test and benchmark.
# Idempotent: packages already present are left alone; safe to run again.
set -euo pipefail
packages=(
  build-essential cmake git
  libopenvdb-dev libboost-iostreams-dev   # distance field (OpenVDB needs boost-iostreams)
  libembree-dev                           # raycasts and closest-point queries
  libeigen3-dev nlohmann-json3-dev libtbb-dev
  libbenchmark-dev catch2
  libcgal-dev libgmp-dev libmpfr-dev      # exact geometric predicates
  parallel                                # sweep scale-out test
  python3-matplotlib python3-numpy        # advol report (plots through /usr/bin/python3)
  clang libclang-rt-dev                   # libFuzzer and its sanitizer runtimes (scripts/fuzz.sh)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then echo "install_deps: need root to install: ${missing[*]}" >&2; exit 1; fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "install_deps: all ${#packages[@]} packages present"
