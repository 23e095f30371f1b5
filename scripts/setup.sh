#!/usr/bin/env bash
# Installs every Debian package rgbdbench needs and builds it (Release) into build/.
# Idempotent; run as root on Debian 12 (or with sudo available). Usage: scripts/setup.sh
# (RGBDBENCH_WERROR=ON scripts/setup.sh: warnings are errors, as in CI).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git
  libopencv-dev libopencv-contrib-dev   # images, drawing, OpenCV's CSRT/KCF/MOSSE baselines
  libeigen3-dev                         # linear algebra (trackers)
  nlohmann-json3-dev                    # JSON configs, results
  libcli11-dev                          # command line
  libtbb-dev                            # parallel loops (trackers)
  libgtest-dev libgmock-dev             # tests
  libbenchmark-dev                      # bench/
  libfftw3-dev                          # the correlation filters' Fourier transforms (FFTW)
  libpcl-dev                            # the pre-image's PCL registration and normals backends
  python3 python3-opencv                # TraX trackers in Python: the example and its test
  ccache                                # rebuilds (and CI's repeated clean builds) reuse objects
)

scripts/install-packages.sh "${packages[@]}"

jobs=$(nproc 2>/dev/null || echo 2)
# RGBDBENCH_WERROR=ON (as .ci/run sets it): compiler warnings are errors.
# ccache: a clean clone rebuilt on the same machine compiles again only what changed (scripts/ccache-env.sh).
source scripts/ccache-env.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DRGBDBENCH_WERROR="${RGBDBENCH_WERROR:-OFF}" \
  "${ccache_launcher[@]}"
cmake --build build -j "$jobs"
echo "setup: built build/rgbdbench and build/plugins/"
