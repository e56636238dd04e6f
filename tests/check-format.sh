#!/usr/bin/env bash
# Our C++ follows .clang-format: this fails, naming the files, when any tracked source is not
# formatted (fix with: git ls-files '*.cpp' '*.h' | xargs clang-format -i).
set -u
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null; then
  echo "clang-format is not installed (bash .ci/setup installs it)"
  exit 1
fi
files=$(git ls-files '*.cpp' '*.h' 2>/dev/null || find server clients tests protocol -name '*.cpp' -o -name '*.h')
bad=$(for f in $files; do clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || echo "$f"; done)
if [ -n "$bad" ]; then
  echo "not formatted by .clang-format:"
  echo "$bad"
  exit 1
fi
echo "all $(echo "$files" | wc -w) C++ files are formatted"
