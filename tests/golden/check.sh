#!/usr/bin/env bash
# The golden results: the SHA-256 of the event log that `cmcl sim` records for each golden
# scenario (index.yaml) and of the results.csv of `cmcl eval` over them with every method, one
# repeat, its timing and revision columns left out and its rows sorted (scripts/compare-results.sh
# --project; docs/determinism.md, "Golden results").
# A change that alters any result fails here; it updates SHA256SUMS with --update and says why
# in docs/results.md.
#
# usage: tests/golden/check.sh CMCL WORKDIR [--update]
set -euo pipefail
if [[ $# -lt 2 || $# -gt 3 || ($# -eq 3 && $3 != --update) ]]; then
  echo "usage: $0 CMCL WORKDIR [--update]" >&2
  exit 2
fi
cmcl=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
export LC_ALL=C

sums="$work/SHA256SUMS"
: >"$sums"
while read -r scenario; do
  name=$(basename "$scenario" .yaml)
  "$cmcl" sim "$here/$scenario" -o "$work/sim-$name" >/dev/null
  echo "$(sha256sum <"$work/sim-$name/events.log" | cut -d' ' -f1)  events/$name.log" >>"$sums"
done < <(sed -n 's/^  - //p' "$here/index.yaml")
"$cmcl" eval --suite "$here/index.yaml" --repeats 1 -o "$work/eval" >/dev/null
"$here/../../scripts/compare-results.sh" --project "$work/eval/results.csv" >"$work/results.csv"
echo "$(sha256sum <"$work/results.csv" | cut -d' ' -f1)  results.csv" >>"$sums"

if [[ $# -eq 3 ]]; then
  cp "$sums" "$here/SHA256SUMS"
  echo "golden: SHA256SUMS updated"
  exit 0
fi
if ! diff -u "$here/SHA256SUMS" "$sums"; then
  echo "golden: results differ from tests/golden/SHA256SUMS (see the outputs in $work)" >&2
  exit 1
fi
echo "golden: $(wc -l <"$sums") files as recorded"
