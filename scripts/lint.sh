#!/usr/bin/env bash
# Style and static checks: clang-format (the repo's .clang-format) on every C++ file, and
# clang-tidy (.clang-tidy) on core against the release preset's compile database.
#   scripts/lint.sh          check (exit 1 on findings)
#   scripts/lint.sh --fix    reformat in place
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
clang-format --dry-run --Werror "${files[@]}"
[ -f build/release/compile_commands.json ] || cmake --preset release >/dev/null
mapfile -t core < <(git ls-files 'core/*.cpp')
clang-tidy -p build/release --quiet "${core[@]}"
