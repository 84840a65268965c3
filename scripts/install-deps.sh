#!/usr/bin/env bash
# Installs the Debian packages cmcl needs, only those that are missing.
set -euo pipefail
packages=(cmake g++ make pkg-config libbox2d-dev libeigen3-dev libopencv-dev libosmesa6-dev libgl-dev
          libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev clang-format git
          clang-14 libclang-rt-14-dev libzstd-dev libsqlite3-dev zlib1g-dev nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "installing: ${missing[*]}" >&2
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
