#!/usr/bin/env bash
# Installs every build and test dependency of shellseg from Debian 12 packages.
# Idempotent: packages already present are skipped by apt-get. Used by the README,
# .ci/run and the Dockerfile alike.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libocct-ocaf-dev libocct-visualization-dev
  libembree-dev
  libgrpc++-dev libgrpc-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  libabsl-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libspdlog-dev libfmt-dev nlohmann-json3-dev
  prometheus-cpp-dev libcivetweb-dev
  python3 python3-grpcio python3-protobuf python3-grpc-tools
  gnuplot-nox curl libpng-dev  # libpng: shellseg-render (tests/eval)
  openssl util-linux  # CLI TLS test certificates; setpriv --pdeathsig in integration tests
  libgoogle-perftools-dev  # tcmalloc for shellseg-server and the benchmarks (issue 5)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
