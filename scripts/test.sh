#!/usr/bin/env bash
# The whole test suite: installs the Debian packages, builds Release and ASan+UBSan and runs every test in both,
# then builds the libFuzzer harnesses (preset fuzz, clang) and runs each for a bounded time (tests/fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
for preset in release asan fuzz; do
  echo "=== MoT tests: $preset ==="
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
