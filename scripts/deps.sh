#!/usr/bin/env bash
# The one list of Debian 12 packages Horopter needs to build, test and run.
# Sourced by demo.sh and test.sh; run it alone to install them.
# Installs only what is missing (needs root, as on the project's machines).
set -euo pipefail

HOROPTER_DEB_PACKAGES=(
  cmake ninja-build g++ pkg-config            # toolchain (CMake >= 3.25)
  libeigen3-dev                               # linear algebra (Eigen 3.4)
  libopencv-dev opencv-data                   # image processing, I/O, cascades
  libosmesa6-dev                              # off-screen OpenGL for the sim module
  libcli11-dev nlohmann-json3-dev             # command lines, JSON
  libgtest-dev libgmock-dev googletest        # unit tests
  libbenchmark-dev                            # microbenchmarks
  zlib1g-dev                                  # tests: reading .npz ground truth
  pybind11-dev python3-dev                    # the Python package (python/), for Debian's /usr/bin/python3
  python3-numpy python3-pytest                # its arrays and its tests
  python3-matplotlib                          # its example's plots
  libjs-three                                 # the demo report's offline 3D view (three.min.js, OrbitControls.js)
  chromium fonts-liberation                   # tests: the demo report in a headless browser (SwiftShader WebGL)
)

horopter_install_deps() {
  local missing=()
  for p in "${HOROPTER_DEB_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed"; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]})); then
    echo "horopter: installing missing Debian packages: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

if [[ "${BASH_SOURCE[0]}" == "${0}" ]]; then
  horopter_install_deps
fi
