#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image
# (the bundle is unpacked into /autograder/source): installs the packages and
# builds sheen from the bundled source tree, sheen/. Written by
# `sheen autograder --out DIR` (docs/deploy.md, "Gradescope").
# SHEEN_SETUP_DRY_RUN=1 prints the commands instead of running them;
# SHEEN_SETUP_OS=ubuntu:22.04 (ID:VERSION_ID) overrides /etc/os-release.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)

run() {
  if [ -n "${SHEEN_SETUP_DRY_RUN:-}" ]; then printf '+ %s\n' "$*"; else "$@"; fi
}

os=${SHEEN_SETUP_OS:-}
if [ -z "$os" ]; then
  # shellcheck disable=SC1091  # the image's own file
  . /etc/os-release
  os="$ID:$VERSION_ID"
fi

packages=(
  build-essential ninja-build pkg-config curl ca-certificates python3-pip
  libegl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0 libglew-dev
  libglm-dev libstb-dev libfmt-dev nlohmann-json3-dev libcli11-dev
)
cxx=g++
case "$os" in
  ubuntu:22.04)  # Gradescope's default base image: GCC 11, CMake 3.22, OpenEXR 2.5
    packages+=(g++-12 zlib1g-dev)
    cxx=g++-12
    ;;
  *)  # Ubuntu 24.04, Debian 12: everything from the distribution
    packages+=(cmake libopenexr-dev)
    ;;
esac

run apt-get update -qq
run env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${packages[@]}"

# sheen needs CMake >= 3.25 and OpenEXR 3; Ubuntu 22.04 has neither: CMake
# from PyPI, Imath and OpenEXR built from their release sources.
build_from_source() {  # NAME URL: configure, build and install into /usr/local
  local name=$1 url=$2 dir=/tmp/sheen-deps/$1
  run mkdir -p "$dir"
  if [ -n "${SHEEN_SETUP_DRY_RUN:-}" ]; then
    printf '+ curl -fsSL %s | tar -xz -C %s --strip-components=1\n' "$url" "$dir"
  else
    curl -fsSL "$url" | tar -xz -C "$dir" --strip-components=1
  fi
  run cmake -S "$dir" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
    -DBUILD_TESTING=OFF -D"${name}"_BUILD_TOOLS=OFF
  run cmake --build "$dir/build"
  run cmake --install "$dir/build"
}
if [ "$os" = ubuntu:22.04 ]; then
  run python3 -m pip install --quiet 'cmake>=3.25'
  build_from_source Imath https://github.com/AcademySoftwareFoundation/Imath/archive/refs/tags/v3.1.11.tar.gz
  build_from_source OpenEXR https://github.com/AcademySoftwareFoundation/openexr/archive/refs/tags/v3.1.13.tar.gz
  run ldconfig
fi

# The grader's build: no tests, no benchmarks; the source tree stays where
# it is (sheen finds its glsl/, scenes/, golden/ and rubric/ there).
run cmake -S "$here/sheen" -B "$here/sheen/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
  -DBUILD_TESTING=OFF -DSHEEN_BENCHMARKS=OFF -DSHEEN_LTO=OFF
run cmake --build "$here/sheen/build" --target sheen
