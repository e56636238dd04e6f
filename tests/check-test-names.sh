#!/usr/bin/env bash
# Catch2 test names become ctest names through catch_discover_tests: a ';' splits one test into
# several that match nothing, and a name ending in ']' merges the names after it; either way
# tests silently stop running. This fails on any such name.
set -u
cd "$(dirname "$0")/.."
bad=$(grep -rnE 'TEST_CASE\("[^"]*(;|\]")' tests clients --include='*.cpp' || true)
if [ -n "$bad" ]; then
  echo "test names that ctest cannot hold (no ';', no trailing ']'):"
  echo "$bad"
  exit 1
fi
echo "all test names are ctest-safe"
