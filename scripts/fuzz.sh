#!/usr/bin/env bash
# Fuzzes every reader and the settings file with libFuzzer (clang, ASan + UBSan).
#   scripts/fuzz.sh [SECONDS_PER_READER]      default 60
# The seed corpus is tests/fuzz/corpus/<reader>/ plus, when present, the real files of
# ../shared/data/external. New inputs go to build/fuzz-corpus/<reader>/ (not the repo);
# a crash leaves its reproducer in build/fuzz-artifacts/ and fails the script. Add the
# reproducer to tests/fuzz/corpus/<reader>/ once fixed: ctest replays that folder.
set -euo pipefail
seconds="${1:-60}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
external="${PUTTKIN_EXTERNAL_DATA_DIR:-$here/../shared/data/external}"

dpkg-query -W -f='${Status}' clang libclang-rt-14-dev 2>/dev/null | grep -c "ok installed" |
  grep -q 2 || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
  --no-install-recommends clang libclang-rt-14-dev >/dev/null; }

cmake --preset fuzz >/dev/null
targets=(xsens_mt_manager xsens_dot numeric_table vicon_csv c3d detect_format settings_file
         session_file)
cmake --build --preset fuzz --target "${targets[@]/#/fuzz_}"

# Real files that seed each reader (copied into the build folder's corpus, never the repo).
seeds_for() {
  case "$1" in
    xsens_mt_manager) ls "$external"/opensim-core/xsens/*.txt ;;
    numeric_table) ls "$external"/xio-fusion/sensor_data.csv ;;
    vicon_csv) ls "$external"/pyomeca-vicon-nexus/markers.csv ;;
    c3d) ls "$external"/btkdata-c3d-org/sample0{1,8}/*.c3d ;;
    detect_format) ls "$external"/opensim-core/xsens/MT2022*.txt ;;
  esac 2>/dev/null || true
}

mkdir -p build/fuzz-artifacts
summary=()
for target in "${targets[@]}"; do
  corpus="build/fuzz-corpus/$target"
  mkdir -p "$corpus"
  cp -n tests/fuzz/corpus/"$target"/* "$corpus"/ 2>/dev/null || true
  for seed in $(seeds_for "$target"); do
    # Large real files slow every execution down; keep their first 64 kB as seeds.
    head -c 65536 "$seed" > "$corpus/external-$(basename "$seed")"
  done
  log="build/fuzz-artifacts/$target.log"
  echo "== fuzzing $target for $seconds s"
  if ! build/fuzz/tests/fuzz/fuzz_"$target" -max_total_time="$seconds" -max_len=65536 \
      -timeout=10 -rss_limit_mb=2048 -artifact_prefix=build/fuzz-artifacts/"$target"- \
      -print_final_stats=1 "$corpus" >"$log" 2>&1; then
    tail -40 "$log"
    echo "fuzz_$target FAILED: reproducer in build/fuzz-artifacts/" >&2
    exit 1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  summary+=("$target: $runs executions, 0 crashes")
done
printf '%s\n' "${summary[@]}"
