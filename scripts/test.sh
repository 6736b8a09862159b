#!/usr/bin/env bash
# Installs, builds and runs every test through ctest (unit, generator, recognition
# accuracy floors, real-corpus invariants, gRPC integration with a real server).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
bash scripts/build.sh
cd "$BUILD_DIR"
ctest --output-on-failure -j "${CTEST_JOBS:-2}" --timeout 1200 "$@"
