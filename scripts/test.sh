#!/usr/bin/env bash
# Builds cmcl and runs the whole test suite, the job array on a throwaway single-node Slurm
# cluster (docs/cluster.md), then the suite again under the sanitizers and every fuzz target for
# a bounded time (fuzz/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
scripts/check-format.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [[ $(id -u) -eq 0 ]]; then
  scripts/cluster-test.sh build/bin/cmcl
else
  sudo scripts/cluster-test.sh build/bin/cmcl
fi
scripts/sanitize.sh
scripts/fuzz.sh
