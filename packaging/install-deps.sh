#!/usr/bin/env bash
# Installs what sarsnap needs on Debian 12, and nothing more.
#   install-deps.sh          to build and run it (packaging/run.sh, build.sh)
#   install-deps.sh --test   also what the test suite, benchmarks, referees, fuzzing and
#                            packaging need (packaging/test.sh, sanitize.sh, fuzz.sh)
# Idempotent: packages already present are not touched, so a second run takes a second.
# Runs apt-get as root directly, or through sudo when not root.
set -euo pipefail
case "${1:-}" in
  "") with_tests=0 ;;
  --test) with_tests=1 ;;
  *) echo "usage: install-deps.sh [--test]" >&2; exit 2 ;;
esac

# Build and run: Qt 6, VTK, GDAL, GeographicLib, OpenCV, a GL stack; the German UI's Qt strings.
packages=(
  build-essential cmake pkg-config ccache
  qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6opengl6-dev
  libvtk9-dev libgdal-dev gdal-bin libgeographiclib-dev libopencv-dev
  nlohmann-json3-dev libgl-dev libxkbcommon-dev libgl1-mesa-dri
  # the German UI: Qt's own strings (standard dialogs)
  qt6-translations-l10n
)
if [ "$with_tests" -eq 1 ]; then
  packages+=(
    # GUI tests run under Xvfb; GRASS r.viewshed is the second shadow referee
    xvfb xauth grass-core
    # packaging: the DEB's dependencies come from dpkg-shlibdeps
    dpkg-dev
    # fuzzing and sanitizers: clang with libFuzzer and the sanitizer runtimes (packaging/fuzz.sh, sanitize.sh)
    clang libclang-rt-14-dev
    # benchmarks: Google Benchmark micro-benchmarks (tests/microbench.cpp)
    libbenchmark-dev
    # batch runs: a real single-node Slurm job array in tests/slurm/slurm_array.sh
    slurm-wlm munge python3
    # portability: the golden requests under qemu as a CPU without AVX (Nehalem) and without
    # AVX-512 (Haswell), tests/portability/cpu_portability.sh
    qemu-user
  )
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
as_root=()
if [ "$(id -u)" -ne 0 ]; then as_root=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
