#!/usr/bin/env bash
# Install the Debian packages quadsplit needs, only those that are missing.
#   install-deps.sh build   compilers, CMake and libraries
#   install-deps.sh test    the above plus the real readers used by the tests
#   install-deps.sh bench   the above plus Gmsh and matplotlib for `make bench-scale` / `make paper`
#   install-deps.sh fuzz    the build packages plus clang and libFuzzer (make fuzz, make fuzz-ci)
set -euo pipefail
build_pkgs=(g++ cmake ninja-build pkg-config libgtest-dev libgmock-dev libbenchmark-dev libcairo2-dev zlib1g-dev
            libcli11-dev nlohmann-json3-dev)
fuzz_pkgs=(clang-14 libclang-rt-14-dev)
test_pkgs=(python3 python3-numpy python3-scipy python3-meshio python3-gmsh python3-vtk9 librsvg2-bin)
bench_pkgs=(python3 python3-numpy python3-gmsh python3-matplotlib python3-pil)
want=("${build_pkgs[@]}")
case "${1:-build}" in
  test) want+=("${test_pkgs[@]}") ;;
  bench) want+=("${bench_pkgs[@]}") ;;
  fuzz) want+=("${fuzz_pkgs[@]}") ;;
esac
missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "installing missing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
