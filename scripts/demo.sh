#!/usr/bin/env bash
# The main job on a shipped example part: installs, builds, and runs the recognizer
# in-process (no server) on examples/, printing the per-type summary.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
BUILD_TARGETS=shellseg bash scripts/build.sh
PART=${1:-examples/ribbed-housing.step}
"$BUILD_DIR/client/shellseg" recognize "$PART"
