#!/usr/bin/env bash
# The main job: installs what is missing, builds, then inspects and exports the bundled
# environments into out/maps and prints a summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
out=out/maps
mkdir -p "$out"
for env in env1 env2 env3; do
  build/bin/cmcl map info "$env"
  build/bin/cmcl map export "$env" -o "$out/$env.yaml"
done
echo
echo "ROS maps of the three environments are in $out/"
