#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine:
#   scripts/puttkin.sh run    install what is missing, build, start the main job
#   scripts/puttkin.sh test   install what is missing, build, run the whole test suite
# Safe to run again: installs only missing packages, builds incrementally (ccache).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
# Let ccache hit across clones in other folders (CI builds a fresh clone each time).
export CCACHE_BASEDIR="$here" CCACHE_NOHASHDIR=true

# Debian 12 packages the build, the tests and the packaging need.
packages=(
  cmake ninja-build g++ ccache pkg-config file dpkg-dev
  libeigen3-dev libceres-dev libnlopt-cxx-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libhdf5-dev
  qtbase5-dev libqt5charts5-dev libqt5svg5-dev libqt5opengl5-dev
  libvtk9-dev libvtk9-qt-dev
  xvfb xauth poppler-utils locales
)

install_missing_packages() {
  local missing=() sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  for package in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  if ((${#missing[@]})); then
    echo "== installing ${#missing[@]} missing Debian packages: ${missing[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
      "${missing[@]}" >/dev/null
  fi
  # The tests check that files use '.' as decimal separator even under a comma locale.
  if ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
    echo "== generating the de_DE.UTF-8 locale for the locale tests"
    $sudo localedef -i de_DE -f UTF-8 de_DE.UTF-8 || echo "(could not generate de_DE.UTF-8; those tests will skip)"
  fi
}

build() {
  local preset="$1"
  echo "== configuring and building preset '$preset'"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -- -j"$(nproc)"
}

run_main_job() {
  # The workstation on the bundled sample session. Without a display (a server, CI) the
  # same session runs headless through puttkin-cli batch instead.
  local gui="build/release/app/gui/puttkin" session="build/release/sample-session/session.json"
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    echo "== starting the workstation on the sample session ($session)"
    exec "$gui" "$session"
  fi
  echo "== no display: analysing the sample session headless (puttkin-cli batch)"
  build/release/app/cli/puttkin-cli batch "$session" --out build/release/sample-results
}

run_tests() {
  echo "== test suite (release build)"
  ctest --preset release
  echo "== core and CLI tests under AddressSanitizer + UndefinedBehaviorSanitizer"
  build asan
  ctest --preset asan
}

command="${1:-}"
case "$command" in
  run)
    install_missing_packages
    build release
    run_main_job
    ;;
  test)
    install_missing_packages
    build release
    run_tests
    ;;
  *)
    echo "usage: scripts/puttkin.sh run|test" >&2
    exit 2
    ;;
esac
