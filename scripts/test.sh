#!/usr/bin/env bash
# The whole test suite: installs the Debian packages, builds Release and ASan+UBSan, runs every test in both.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
for preset in release asan; do
  echo "=== MoT tests: $preset ==="
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset"
done
