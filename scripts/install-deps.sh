#!/usr/bin/env bash
# Installs Sinew's Debian build dependencies when (and only when) some are missing.
# Idempotent; works as root without sudo; runs `apt-get update` only if needed.
set -euo pipefail
PKGS=(build-essential cmake pkg-config
      libsimbody-dev libeigen3-dev libsundials-dev coinor-libipopt-dev
      libpugixml-dev libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev
      libbenchmark-dev liblapack-dev
      python3 chromium libjs-three fonts-dejavu-core libceres-dev libopenmpi-dev openmpi-bin
      pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
      clang clang-tidy cppcheck)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "[install-deps] installing: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
