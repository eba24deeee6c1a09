#!/usr/bin/env bash
# Exo Studio set-up on Debian 12, as root (or with sudo). Idempotent: installs only what is
# missing, then configures and builds (Release, Ninja) in build/.
#
#   tools/bootstrap.sh studio   install, build, start the studio on the default wearer
#   tools/bootstrap.sh test     install, build, check the formatting, run the whole test suite
#                               (ctest), then the core, CLI and widget tests again under
#                               ASan+UBSan (build-asan/)
#                               and the threaded preview under TSan (build-tsan/)
#   tools/bootstrap.sh build    install and build only
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

packages=(
  build-essential cmake ninja-build pkg-config git dpkg-dev file
  qt6-base-dev qt6-base-dev-tools qt6-charts-dev qt6-svg-dev libqt6opengl6-dev qt6-qpa-plugins
  libeigen3-dev libassimp-dev libopencv-dev libopencv-contrib-dev
  libgtest-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev libsodium-dev
  clang clang-format libclang-rt-14-dev python3-jsonschema python3-numpy locales
  xvfb xauth libgl1-mesa-dri imagemagick fonts-dejavu-core poppler-utils
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]} == 0)); then
    echo "bootstrap: all ${#packages[@]} Debian packages present"
    return
  fi
  echo "bootstrap: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {  # build DIR [cmake args...]
  local dir=$1
  shift
  cmake -S "$here" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$dir"
}

have_display() { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }

case "${1:-}" in
  studio)
    install_missing
    build build
    if have_display; then
      exec build/app/studio/exostudio
    fi
    echo "bootstrap: no display; running the studio under Xvfb and saving build/studio.png"
    xvfb-run -a -s "-screen 0 1600x1000x24" build/app/studio/exostudio --screenshot build/studio.png
    echo "bootstrap: screenshot in $here/build/studio.png"
    ;;
  test)
    install_missing
    start=$(date +%s)
    tools/format-check.sh
    build build -DEXOSTUDIO_WERROR=ON
    ctest --test-dir build --output-on-failure -j2
    # Every core, CLI and widget test again under AddressSanitizer + UndefinedBehaviorSanitizer
    # (the widgets offscreen): any report fails. The studio program and its window tests run in
    # the Release pass only: under ASan they were a third of CI's time (D-CI-5). tools/lsan.supp lists the leaks of system libraries. The
    # table of 262 bad flag values (4.5 min under ASan, the same parser each time) runs in the
    # Release pass only; the other CliBadValues cases run here (docs/decisions.md D-BAD-CLI-5).
    # Debug (assertions, Eigen's NaN-initialised matrices) at -O1, as ASan's authors advise: the
    # tests run about twice as fast as at -O0 (docs/decisions.md D-CI-1).
    # The detector accuracy sweeps and the CLI video case (the same OpenCV calls on hundreds of
    # frames) run in the Release pass only, to keep CI under 40 minutes (D-CI-2).
    build build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O1 -DEXOSTUDIO_SANITIZE=address \
      -DEXOSTUDIO_BUILD_GUI=OFF -DEXOSTUDIO_WERROR=ON
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      LSAN_OPTIONS=suppressions=$here/tools/lsan.supp:print_suppressions=0 \
      ctest --test-dir build-asan --output-on-failure -j2 \
      -E '^CliBadValues[.]EveryNumericFlag|^Accuracy[.]|^CliMeasure[.]Video|^test_arm_view_gl$'  # D-CI-2, D-3D-4
    # The threaded code (the controller preview on a shared motorised model) under
    # ThreadSanitizer. Qt is not built with TSan, so the GUI's worker is not run here: the
    # model and the preview it runs are (docs/decisions.md D-STUDIO-CONTROL-6).
    cmake -S "$here" -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEXOSTUDIO_SANITIZE=thread \
      -DEXOSTUDIO_BUILD_GUI=OFF -DEXOSTUDIO_BUILD_APPS=OFF -DEXOSTUDIO_WERROR=ON >/dev/null
    cmake --build build-tsan --target test_control
    TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
      build-tsan/tests/control/test_control --gtest_filter='PreviewPolicy.*:MotorisedAssist.*'
    echo "bootstrap: build and tests took $(($(date +%s) - start)) s"
    ;;
  build)
    install_missing
    build build
    ;;
  *)
    sed -n '2,11p' "$0"
    exit 2
    ;;
esac
