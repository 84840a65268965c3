#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the demo scenario with Compress++ in the
# loop, writes its trajectories, metrics, pictures and video into out/demo, and prints the result.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
out=out/demo
build/bin/cmcl run scenarios/demo.yaml --method compresspp --video -o "$out" >/dev/null
robot_b_summary() {
  # metrics.json is one line of JSON; pull robot B's fields without extra tools.
  local json key
  json=$(cat "$out/metrics.json")
  for key in success convergence_time_s ate_position_m exchanges bytes_total; do
    value=$(sed -E "s/.*\"B\":\{[^}]*\"$key\":([^,}]*).*/\1/" <<<"$json")
    if [[ $value =~ ^-?[0-9.eE+-]+$ ]]; then printf '%s=%.4g ' "$key" "$value"; else printf '%s=%s ' "$key" "$value"; fi
  done
}
echo "demo (Env2, compresspp): robot B $(robot_b_summary)"
echo "results in $out/: metrics.json, A_est.tum, B_est.tum, exchanges.csv, summary.png, first_detection.png, run.mp4"
