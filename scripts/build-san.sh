#!/usr/bin/env bash
# Configures and builds build-san/ with clang 14, AddressSanitizer, UndefinedBehaviorSanitizer
# (any report aborts) and libFuzzer's coverage hooks (CMCL_FUZZ, fuzz/README.md): the fuzz
# targets and the test programs of the modules that read input. -O1 and line tables keep the
# build short while reports keep their stacks. Shared by scripts/sanitize.sh and scripts/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
CC=clang-14 CXX=clang++-14 cmake -S . -B build-san -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMCL_FUZZ=ON -DCMCL_BUILD_BENCHMARKS=OFF -DCMCL_BUILD_PYTHON=OFF > /dev/null
cmake --build build-san -j "${CMCL_JOBS:-$(nproc)}" --target cmcl_fuzzers core_tests localization_tests world_tests scenarios_tests sim_tests ros_tests eval_tests report_tests fuzz_tests
