#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build-fuzz/, writes the seed corpus and runs
# every target for a bounded time; any crash, leak, sanitizer report or timeout fails.
#   bash fuzz/run.sh [SECONDS_PER_TARGET]     (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
BUILD_DIR="${GSBUMP_FUZZ_BUILD_DIR:-build-fuzz}"
mkdir -p "$BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DGSBUMP_FUZZ=ON -DGSBUMP_BUILD_TESTS=OFF -DGSBUMP_BUILD_BENCHMARKS=OFF > "$BUILD_DIR/configure.log" 2>&1 \
  || { cat "$BUILD_DIR/configure.log"; exit 1; }
targets=(fuzz_obj fuzz_gltf fuzz_image fuzz_tangents)
cmake --build "$BUILD_DIR" -j"$(nproc)" --target "${targets[@]}" fuzz_make_seeds
seeds="$BUILD_DIR/seeds"
rm -rf "$seeds"
"$BUILD_DIR/fuzz/fuzz_make_seeds" "$seeds"
status=0
for t in "${targets[@]}"; do
  name="${t#fuzz_}"
  corpus="$BUILD_DIR/corpus/$name"
  mkdir -p "$corpus" "$BUILD_DIR/findings/$name"
  log="$BUILD_DIR/$t.log"
  # New inputs go to corpus/ (the seeds stay as written); a finding goes to findings/.
  if "$BUILD_DIR/fuzz/$t" "$corpus" "$seeds/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -artifact_prefix="$BUILD_DIR/findings/$name/" -print_final_stats=1 > "$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz: $t ok, $runs executions in ${seconds}s"
  else
    echo "fuzz: $t FAILED (log $log, inputs in $BUILD_DIR/findings/$name/)"
    tail -40 "$log"
    status=1
  fi
done
exit $status
