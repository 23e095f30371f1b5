#!/usr/bin/env bash
# Installs every Debian package rgbdbench needs and builds it (Release) into build/.
# Idempotent; run as root on Debian 12 (or with sudo available). Usage: scripts/setup.sh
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
  libpcl-dev                            # the pre-image's PCL registration and normals backends
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
echo "setup: built build/rgbdbench and build/plugins/"
