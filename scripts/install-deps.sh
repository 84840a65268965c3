#!/usr/bin/env bash
# Installs the Debian packages cmcl needs, only those that are missing.
set -euo pipefail
packages=(cmake g++ make pkg-config libbox2d-dev libeigen3-dev libopencv-dev libosmesa6-dev libgl-dev
          libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev clang-format git
          clang-14 libclang-rt-14-dev libzstd-dev libsqlite3-dev zlib1g-dev
          python3 python3-dev pybind11-dev python3-numpy python3-pytest python3-pandas)
# Node.js and npm only for the test that reads bags with the MCAP project's reader (docs/ros.md);
# a Node.js that came with its own npm counts.
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} > 0)); then
  echo "installing: ${missing[*]}" >&2
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
# The reader test's npm packages, as package-lock.json pins them.
reader="$(dirname "$0")/../tests/ros/reader"
if ! cmp -s "$reader/package-lock.json" "$reader/node_modules/.installed-lock.json" 2>/dev/null; then
  echo "installing the bag reader test's npm packages" >&2
  npm ci --prefix "$reader" --no-audit --no-fund --loglevel=error >&2
  cp "$reader/package-lock.json" "$reader/node_modules/.installed-lock.json"
fi
