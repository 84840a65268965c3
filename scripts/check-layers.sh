#!/usr/bin/env bash
# Checks the layers of docs/architecture.md: each module includes the headers of the modules
# below it only, and the estimator (localization/) includes no file or stream I/O.
#
# usage: scripts/check-layers.sh   (exit 0 when every include is allowed, 1 otherwise)
set -euo pipefail
cd "$(dirname "$0")/.."

declare -A allowed=(
  [core]="core"
  [localization]="core localization"
  [world]="core world"
  [robots]="core localization world robots"
  [scenarios]="core localization world robots scenarios"
  [sim]="core localization world robots scenarios sim"
  [render]="core render"
  [viz]="core localization world robots scenarios sim render viz"
  [ros]="core ros"
  [eval]="core localization world robots scenarios sim ros eval"
  [report]="core localization world robots scenarios sim ros eval render report"
)
bad=0
for module in "${!allowed[@]}"; do
  while IFS= read -r line; do
    file=${line%%:*}
    used=$(sed -n 's|.*#include "cmcl/\([a-z]*\)/.*|\1|p' <<<"$line")
    if [[ -n $used && " ${allowed[$module]} " != *" $used "* ]]; then
      echo "check-layers: $file includes cmcl/$used/, which $module may not use" >&2
      bad=1
    fi
  done < <(grep -rn '#include "cmcl/' "$module" --include='*.hpp' --include='*.cpp' || true)
done
# The estimator takes plain arrays and bytes: no files, streams or terminals.
if grep -rnE '#include <(fstream|iostream|cstdio|filesystem)>|#include "cmcl/core/(output_file|csv|image_codec|media_plugin)\.hpp"' localization; then
  echo "check-layers: localization/ includes file or stream I/O" >&2
  bad=1
fi
if ((bad)); then exit 1; fi
echo "check-layers: every include follows docs/architecture.md"
