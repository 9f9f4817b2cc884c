#!/usr/bin/env bash
# suffosion's one entry point on a fresh Debian 12 machine: installs the Debian packages that are missing
# (apt-get, non-interactive; nothing when all are there), configures and builds, then does what it is asked.
#
#   ./setup.sh run     build, then the main job: the example site (the Chécy priors) assessed into out/checy_2016
#   ./setup.sh test    build, then the tests: unit, regression and the short validation (CTest)
#   ./setup.sh long    build, then the long validation cases (minutes)
#   ./setup.sh bench   build, then the benchmarks of bench/ (JSON in build/bench/)
#   ./setup.sh sanitize  an ASan + UBSan build (build-sanitize), then its unit and regression tests
#   ./setup.sh fuzz [SECONDS]  a clang libFuzzer build (build-fuzz), then each target for SECONDS (60)
#   ./setup.sh build   install and build only
#
# Environment: SUFFOSION_BUILD_DIR (default build), SUFFOSION_NATIVE=ON|OFF (-march=native, default ON: this machine builds for itself),
# SUFFOSION_WERROR=ON|OFF (warnings as errors; CI sets ON), SUFFOSION_JOBS (default: all cores).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

action="${1:-run}"
case "$action" in run|test|long|bench|sanitize|fuzz|build) ;; *)
  echo "usage: $0 run|test|long|bench|sanitize|fuzz [SECONDS]|build" >&2; exit 2 ;;
esac

build_packages=(g++ cmake ninja-build pkg-config git
  libeigen3-dev libgsl-dev libnlopt-cxx-dev libsqlite3-dev sqlite3 libfccp-dev
  catch2 libtomlplusplus-dev libcli11-dev libpng-dev zlib1g-dev)
# The tests read the VTK files back with the VTK library (python3-vtk9: `import vtk` in Debian's python3).
# The farm's test runs `suffosion atlas` under mpirun (libopenmpi-dev builds it in, openmpi-bin runs it).
test_packages=(python3-vtk9 libopenmpi-dev openmpi-bin)
# The fuzz targets need clang with its libFuzzer and sanitizer runtimes, and clang's OpenMP.
fuzz_packages=(clang libclang-rt-14-dev libomp-14-dev)

wanted=("${build_packages[@]}")
case "$action" in test|long|sanitize) wanted+=("${test_packages[@]}") ;; fuzz) wanted+=("${fuzz_packages[@]}") ;; esac

missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing missing Debian packages: ${missing[*]}"
  if [ "$(id -u)" -eq 0 ]; then sudo_cmd=(); elif command -v sudo >/dev/null; then sudo_cmd=(sudo); else
    echo "setup: these packages are missing and this is not root: ${missing[*]}" >&2
    echo "setup: run as root, or install them with apt-get" >&2; exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs="${SUFFOSION_JOBS:-$(nproc)}"
case "$action" in
  sanitize)  # the program and the tests, every module under ASan and UBSan (undefined behaviour stops them)
    # Portable code (no -march=native): with -O2 and this machine's FMA, the dry scene's cohesionless grains
    # arched over its 3.3-diameter orifice and sank 0.1 mm, where the release build's drain more than the
    # 3 mm its test asks (docs/validation.md).
    build_dir="${SUFFOSION_BUILD_DIR:-build-sanitize}"
    # Without MPI: Open MPI's own allocations left at its exit read as leaks; the farm's test is left out.
    cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSUFFOSION_SANITIZE=ON \
      -DSUFFOSION_BENCH=OFF -DSUFFOSION_NATIVE=OFF -DSUFFOSION_MPI=OFF >/dev/null
    targets=(--target suffosion tests_unit tests_regression) ;;
  fuzz)  # clang: libFuzzer and the sanitizers
    build_dir="${SUFFOSION_BUILD_DIR:-build-fuzz}"
    cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_C_COMPILER=clang -DSUFFOSION_FUZZ=ON -DSUFFOSION_TESTS=OFF -DSUFFOSION_BENCH=OFF >/dev/null
    targets=(--target fuzz_scene fuzz_site fuzz_tables fuzz_checkpoint) ;;
  *)
    build_dir="${SUFFOSION_BUILD_DIR:-build}"
    # -U 'MPI_*': MPI is looked for again, so that a build made before `test` installed Open MPI gains it.
    cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -U 'MPI_*' \
      -DSUFFOSION_NATIVE="${SUFFOSION_NATIVE:-ON}" -DSUFFOSION_WERROR="${SUFFOSION_WERROR:-OFF}" >/dev/null
    targets=()
    [ "$action" = run ] && targets=(--target suffosion) ;;  # the main job needs only the program
esac
cmake --build "$build_dir" -j "$jobs" "${targets[@]}"

case "$action" in
  run)   "$build_dir/app/suffosion" assess data/sites/checy_2016.toml --out out/checy_2016 ;;
  test)  ctest --test-dir "$build_dir" -L 'unit|regression|validation' -LE long --output-on-failure -j "$jobs" ;;
  long)  ctest --test-dir "$build_dir" -L long --output-on-failure ;;
  # Three long coupled runs are left out (10, 15 and 3 minutes under the sanitizers on 2 cores; their
  # code runs in the shorter sinkhole tests): the resolution ladder, the small scene's regimes, the
  # calibration table; and the MPI farm's test (this build has no MPI; its study code runs serially in the
  # atlas's test).
  sanitize) ctest --test-dir "$build_dir" -L 'unit|regression' --output-on-failure -j "$jobs" \
              -E 'resolution ladder|the small scene.s regimes|verify calibration prints|mpirun -np 3' ;;
  fuzz)  fuzz/run.sh "$build_dir" "${2:-60}" ;;
  bench) (cd "$build_dir/bench" && ./bench_lbm --json bench_lbm.json && ./bench_dem --json bench_dem.json &&
           ./bench_coupled --json bench_coupled.json) ;;
  build) ;;
esac
