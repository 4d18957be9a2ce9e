#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine (run as root, or with the
# packages already installed):
#   scripts/bootstrap.sh run    install what is missing, build Release, run an example
#   scripts/bootstrap.sh test   install what is missing, build Release, run every test
#   scripts/bootstrap.sh asan   the same tests under AddressSanitizer + UBSan
#   scripts/bootstrap.sh tsan   the concurrency tests under ThreadSanitizer
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake make pkg-config googletest libgtest-dev libgmock-dev libbenchmark-dev
          libcli11-dev libfmt-dev nlohmann-json3-dev liblcms2-dev libopencolorio-dev
          libopenimageio-dev libpng-dev zlib1g-dev libjpeg62-turbo-dev libgif-dev libtbb-dev libhwy-dev
          imagemagick pngquant)  # the last two: the palette-quality comparison test

source scripts/debian-packages.sh

jobs=$(nproc 2>/dev/null || echo 2)
build() {  # preset
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$jobs"
}

case "${1:-}" in
  run)
    install_missing bootstrap "${packages[@]}"
    build release
    exe=build/release/cli/colourconv
    echo "\$ colourconv spectrum examples/orange_reflectance.csv"
    "$exe" spectrum examples/orange_reflectance.csv
    echo
    echo "\$ colourconv spectrum examples/white_led.csv --emissive"
    "$exe" spectrum examples/white_led.csv --emissive
    echo
    echo "\$ colourconv describe 0.3127,0.3290"
    "$exe" describe 0.3127,0.3290
    echo
    echo "\$ colourconv image examples/ocean.png build/release/ocean.gif --cycle 2:5:1 --frames 4 --describe"
    "$exe" image examples/ocean.png build/release/ocean.gif --cycle 2:5:1 --frames 4 --describe
    ;;
  test)
    install_missing bootstrap "${packages[@]}"
    build release
    ctest --preset release
    ;;
  asan)
    install_missing bootstrap "${packages[@]}"
    build asan
    ctest --preset asan
    ;;
  tsan)
    install_missing bootstrap "${packages[@]}"
    build tsan
    ctest --preset tsan
    ;;
  *)
    echo "usage: scripts/bootstrap.sh run|test|asan|tsan" >&2
    exit 2
    ;;
esac
