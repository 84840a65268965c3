#!/usr/bin/env bash
# Bags of runs the project has not seen, read with the MCAP project's own reader and Foxglove's CDR
# deserializer (tests/ros/reader/read_bag.test.mjs), and `cmcl export bag` against `cmcl run --bag`.
#
# usage: tests/ros/reader_test.sh CMCL WORKDIR
set -euo pipefail
cmcl=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
if [[ ! -d $here/reader/node_modules ]]; then
  echo "reader-test: tests/ros/reader/node_modules is missing: run scripts/install-deps.sh" >&2
  exit 1
fi

# A generated pair in env1, its copy with walkers, clutter and sensor faults, and a team of three.
"$cmcl" scenario generate --env env1 --count 1 --seed 20261225 --name unseen -o "$work/pair" >/dev/null
"$cmcl" scenario perturb --profile realistic "$work/pair" -o "$work/realistic" >/dev/null
"$cmcl" scenario generate --env env2 --count 1 --seed 4242 --robots 3 --name team -o "$work/team" >/dev/null
"$cmcl" run "$work/pair/unseen_00.yaml" --method kmeans --particles 2000 -o "$work/run-pair" --bag >/dev/null
"$cmcl" run "$work/realistic/unseen_00.yaml" --method compresspp --particles 2000 -o "$work/run-realistic" --bag >/dev/null
"$cmcl" run "$work/team/team_00.yaml" --method prorok --particles 1000 -o "$work/run-team" --bag >/dev/null

# The same bag, written live and exported afterwards from the folder's event log.
"$cmcl" run "$work/pair/unseen_00.yaml" --method kmeans --particles 2000 -o "$work/exported" >/dev/null
"$cmcl" export bag "$work/exported" >/dev/null
if ! cmp "$work/run-pair/run.mcap" "$work/exported/run.mcap"; then
  echo "reader-test: cmcl export bag wrote another bag than cmcl run --bag" >&2
  exit 1
fi

CMCL_RUN_DIRS="$work/run-pair:$work/run-realistic:$work/run-team" node --test "$here/reader/read_bag.test.mjs"
