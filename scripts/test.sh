#!/usr/bin/env bash
# Builds cmcl and runs the whole test suite, then the suite again under the sanitizers and every
# fuzz target for a bounded time (fuzz/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
scripts/check-format.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
scripts/sanitize.sh
scripts/fuzz.sh
