#!/usr/bin/env bash
# bench/peers/run_peers.sh: advol against TetGen, Gmsh, Netgen and CGAL Mesh_3 on the same models at
# the same target edge length, one tool at a time and one thread each. Installs the Debian peers that
# are missing, builds bench/peers/cgal_mesh3.cpp with g++ (outside advol's CMake build), builds advol
# if build/advol is missing, then runs bench/peers/peers.py, which measures, evaluates, caches and
# writes bench/peers/RESULTS.md and results.json. See bench/peers/README.md.
#
#   bash bench/peers/run_peers.sh [--models a,b] [--tools tetgen,gmsh,netgen,cgal,advol] [--edge 0.02]
#                                 [--timeout 600] [--results-dir /tmp/advol-peers] [--advol-timeout S]
#                                 [--resume] [--report-only] [--no-install] ...   (peers.py --help: all)
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
python=/usr/bin/python3   # Debian's python: numpy is a Debian package there, and so is python3-netgen

results_dir=/tmp/advol-peers
advol="$repo/build/advol"
tool_list="tetgen,gmsh,netgen,cgal,advol"
install=1
report_only=0
forward=()
while (($#)); do
  case "$1" in
    --no-install) install=0; shift ;;
    --results-dir) results_dir="$2"; shift 2 ;;   # passed to peers.py explicitly below
    --advol) advol="$2"; shift 2 ;;               # likewise
    --tools) tool_list="$2"; forward+=("$1" "$2"); shift 2 ;;
    --report-only) report_only=1; forward+=("$1"); shift ;;
    -h|--help) exec "$python" "$here/peers.py" --help ;;
    *) forward+=("$1"); shift ;;
  esac
done
has_tool() { [[ ",$tool_list," == *",$1,"* ]]; }

# --- Debian packages --------------------------------------------------------------------------------
need=(time)                      # /usr/bin/time -v measures wall time and peak memory
has_tool tetgen && need+=(tetgen)
has_tool gmsh && need+=(gmsh)
# Debian's `netgen` executable cannot mesh headless (see README); its Python bindings can.
has_tool netgen && need+=(python3-netgen)
has_tool cgal && need+=(libcgal-dev libgmp-dev libmpfr-dev g++)
missing=()
for p in "${need[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((report_only == 0 && ${#missing[@]})); then
  if ((install == 0)); then
    echo "run_peers: missing Debian packages: ${missing[*]} (rerun without --no-install)" >&2; exit 2
  fi
  sudo=""; ((EUID == 0)) || sudo="sudo"
  echo "run_peers: installing ${missing[*]}"
  $sudo apt-get install -y --no-install-recommends "${missing[@]}" ||
    { $sudo apt-get update && $sudo apt-get install -y --no-install-recommends "${missing[@]}"; }
fi

# --- the CGAL Mesh_3 program (rebuilt when its source is newer) -------------------------------------
cgal_bin="$results_dir/cgal-build/cgal_mesh3"
if ((report_only == 0)) && has_tool cgal && [[ ! -x "$cgal_bin" || "$here/cgal_mesh3.cpp" -nt "$cgal_bin" ]]; then
  mkdir -p "$(dirname "$cgal_bin")"
  echo "run_peers: building $cgal_bin (g++ -O2, header-only CGAL; takes a minute or two)"
  g++ -std=c++17 -O2 -DNDEBUG -DCGAL_NDEBUG -o "$cgal_bin.tmp" "$here/cgal_mesh3.cpp" -lgmp -lmpfr
  mv "$cgal_bin.tmp" "$cgal_bin"
fi

# --- advol (built only when missing, so a clean checkout works) -------------------------------------
if ((report_only == 0)) && [[ ! -x "$advol" ]]; then
  if [[ "$advol" == "$repo/build/advol" ]]; then
    echo "run_peers: $advol missing: building it (Release, -j2)"
    cmake -S "$repo" -B "$repo/build" -DCMAKE_BUILD_TYPE=Release
    cmake --build "$repo/build" -j2 --target advol
  else
    echo "run_peers: $advol does not exist" >&2; exit 2
  fi
fi

exec "$python" "$here/peers.py" --results-dir "$results_dir" --advol "$advol" --cgal "$cgal_bin" "${forward[@]}"
