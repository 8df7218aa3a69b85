#!/usr/bin/env bash
# The main job: installs the Debian packages, builds Release, runs the `mot` command on COMAN.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target mot_app
models=../shared/models
[[ -d $models ]] || models=models
build/release/apps/mot info "$models/coman/coman_floating_base.urdf" --srdf "$models/coman/coman_floating_base.srdf"
