#!/usr/bin/env bash
# gsbump bootstrap for a fresh Debian 12 machine. Idempotent.
#
#   bash scripts/bootstrap.sh run    install what is missing, build (Release), run the main job
#   bash scripts/bootstrap.sh test   install what is missing, build (Release), run the CTest suite
#   bash scripts/bootstrap.sh deps   only install what is missing
#
# Packages (docs/dependencies.md says why each one):
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  cmake g++ make pkg-config   # toolchain
  libglm-dev                  # vector math (header-only, no GL)
  libegl-dev libegl-mesa0     # EGL headers/loader (glvnd) and Mesa's EGL vendor
  libopengl-dev               # glvnd's libOpenGL, which examples/integrate links (its own GL, no loader)
  libgl1-mesa-dri             # llvmpipe, the software GL driver EGL loads
  libosmesa6-dev              # OSMesa off-screen contexts
  python3-glad                # glad2: generates the GL 4.5 core loader at build time, offline
  libstb-dev                  # stb_image / stb_image_write for PNG
  libgtest-dev                # GoogleTest
  libbenchmark-dev            # Google Benchmark (benchmarks/; CI only smoke-runs it)
  libtinyobjloader-dev        # Wavefront OBJ parser (--mesh)
  libtinygltf-dev             # glTF 2.0 parser (--mesh), a compiled library with its JSON and stb_image inside
  libembree-dev               # Embree ray-tracing kernels: gsbump bake casts its rays with them
  nlohmann-json3-dev          # the JSON the CLI prints (compare --json, stability --json), header-only
  clang libclang-rt-dev       # libFuzzer and the sanitizer runtimes for fuzz/ (CI runs the fuzzers)
  clang-format                # scripts/format-check.sh: the C++ sources against .clang-format
  libglfw3-dev                # GLFW: the window and GL 4.5 core context of gsbump demo
  xvfb xauth                  # virtual X server (xvfb-run) so the demo's tests run without a display
)

mode="${1:-run}"
case "$mode" in
  run|test|deps) ;;
  *) echo "usage: scripts/bootstrap.sh run|test|deps" >&2; exit 2 ;;
esac

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "bootstrap: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "$mode" = deps ] && exit 0

# The study page's browser test (tests/browser/): Debian's chromium, headless. Test mode
# only: nothing else runs a browser.
if [ "$mode" = test ] && ! dpkg-query -W -f='${Status}' chromium 2>/dev/null | grep -q "install ok installed"; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "bootstrap: installing chromium"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends chromium
fi

# The tests' Node tools (tests/package.json: the Khronos glTF-Validator that tests/export
# runs on every exported file), pinned by tests/package-lock.json. Debian's nodejs and
# npm only where no node/npm is on the PATH; `npm ci` again when the lock file changed.
if [ "$mode" = test ]; then
  if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    echo "bootstrap: installing nodejs npm"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
  fi
  if [ ! -f tests/node_modules/.package-lock.json ] || [ tests/package-lock.json -nt tests/node_modules/.package-lock.json ]; then
    echo "bootstrap: npm ci --prefix tests"
    npm ci --prefix tests --no-audit --no-fund
  fi
fi

BUILD_DIR="${GSBUMP_BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j"$(nproc)"

case "$mode" in
  run)  "$BUILD_DIR/gsbump" ;;
  test) ctest --test-dir "$BUILD_DIR" --output-on-failure ;;
esac
