#!/usr/bin/env bash
# The test programs of the modules that read input (core, localization, world, scenarios, sim, eval,
# report and the fuzz regressions), built by scripts/build-san.sh with AddressSanitizer and
# UndefinedBehaviorSanitizer; any report aborts the test that triggered it (fuzz/README.md).
# The commands' tests (apps), rendering and pictures run in the ordinary build only: they repeat
# these code paths through the binary and OSMesa, at many times the cost under the sanitizers.
# Left out by default (CMCL_SANITIZE_EXCLUDE, a ctest regex, replaces the list): the statistical
# Compress++ tests and the global-localization run, minutes each under the sanitizers for code
# that the other tests of the stage cover.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build-san.sh
jobs="${CMCL_JOBS:-$(nproc)}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
exclude="${CMCL_SANITIZE_EXCLUDE-KernelThinningStatistics|GlobalLocalizationConverges}"
ctest --test-dir build-san --output-on-failure -j "$jobs" -L "^(core|localization|world|scenarios|sim|ros|eval|report|fuzz)$" ${exclude:+-E "$exclude"}
echo "sanitize: the tests pass under AddressSanitizer and UndefinedBehaviorSanitizer"
