#!/usr/bin/env bash
# Builds the release preset and runs the Google Benchmark programs; prints medians.
#   scripts/bench.sh [extra benchmark flags]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cmake --preset release >/dev/null
cmake --build --preset release --target puttkin_bench_readers puttkin_bench_pipelines
for bench in puttkin_bench_readers puttkin_bench_pipelines; do
  "build/release/tests/bench/$bench" --benchmark_repetitions=7 \
    --benchmark_report_aggregates_only=true "$@"
done
