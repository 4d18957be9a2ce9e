#!/usr/bin/env bash
# Builds the libraries and the colourconv tool for 64-bit Arm Linux with
# Debian's cross compiler, to show that the project builds off x86: the SIMD
# kernels are Highway's, compiled there for NEON and SVE.
#
#   scripts/cross-compile.sh          (as root: installs what is missing first)
#
# Installs g++-aarch64-linux-gnu and the arm64 builds of the libraries the
# build links (multiarch), then configures with cmake/aarch64-linux-gnu.cmake
# in build/aarch64 — without the tests (they run the programs) and without the
# OpenImageIO module (its arm64 dependencies are some hundreds of packages;
# without it TIFF, JPEG and OpenEXR files are refused with a message) — and
# checks that what it made is AArch64 code.
set -euo pipefail
cd "$(dirname "$0")/.."

arch=arm64 triplet=aarch64-linux-gnu
packages=(g++-$triplet cmake make pkg-config file libcli11-dev nlohmann-json3-dev
          libfmt-dev:$arch libhwy-dev:$arch libtbb-dev:$arch libpng-dev:$arch zlib1g-dev:$arch
          liblcms2-dev:$arch libjpeg62-turbo-dev:$arch libgif-dev:$arch)

source scripts/debian-packages.sh
install_missing cross-compile --arch $arch "${packages[@]}"

cmake -S . -B build/aarch64 -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake \
  -DCMAKE_BUILD_TYPE=Release -DCOLOURCONV_BUILD_TESTS=OFF -DCOLOURCONV_BUILD_BENCHMARKS=OFF \
  -DCOLOURCONV_OIIO_MODULE=OFF >/dev/null
cmake --build build/aarch64 -j "$(nproc 2>/dev/null || echo 2)"

exe=build/aarch64/cli/colourconv
description=$(file -b "$exe")
if [[ $description != *"ARM aarch64"* ]]; then
  echo "cross-compile: $exe is not AArch64 code: $description" >&2
  exit 1
fi
echo "cross-compile: $exe: $description"
# Where an AArch64 emulator is installed (Debian's qemu-user), the program
# runs too, its SIMD on the emulator's NEON or SVE.
if command -v qemu-aarch64 >/dev/null; then
  qemu-aarch64 -L /usr/$triplet "$exe" convert srgb lab 1 0 0
fi
