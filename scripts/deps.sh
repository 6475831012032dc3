#!/usr/bin/env bash
# Installs the Debian 12 packages agm builds with, when any is missing. Sourced by the
# other scripts; safe to run again (it only calls apt-get when something is absent).
set -euo pipefail

AGM_PACKAGES=(
  build-essential cmake ninja-build pkg-config python3
  libeigen3-dev liboctomap-dev libopencv-dev libbox2d-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  python3-scipy python3-yaml python3-pil
)

agm_install_deps() {
  local missing=()
  for package in "${AGM_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "agm: installing missing Debian packages: ${missing[*]}" >&2
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

# Prints the generator flag for a new build folder DIR: Ninja, whose schedule starts a target's
# files before the libraries it links are linked (Make's waits), keeping both cores busy. A
# folder configured before keeps its generator (CMake refuses to switch it).
agm_generator_args() {
  if [ ! -f "$1/CMakeCache.txt" ]; then echo "-G Ninja"; fi
}
