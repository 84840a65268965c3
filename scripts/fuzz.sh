#!/usr/bin/env bash
# Runs each libFuzzer target of build-san/ (scripts/build-san.sh) for a bounded time over a copy of
# its seed corpus (fuzz/corpus/<target>/), so the repository is not modified. Fails when a target
# reports a crash, a hang, a leak or a sanitizer report; what it found is kept in
# build-san/findings/<target>/ (fuzz/README.md says how to turn it into a regression test).
#
#   CMCL_FUZZ_SECONDS   time per target, s (default 20)
#   CMCL_FUZZ_TIMEOUT   one input taking longer is a hang, s (default 10)
#   CMCL_FUZZ_RSS_MB    memory limit of a target, MB (default 2048)
#   CMCL_FUZZ_TARGETS   the targets to run (default: all of them)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${CMCL_FUZZ_SECONDS:-20}"
timeout="${CMCL_FUZZ_TIMEOUT:-10}"
rss_mb="${CMCL_FUZZ_RSS_MB:-2048}"
targets=(${CMCL_FUZZ_TARGETS:-scenario world ros_map event_log message results bag})

scripts/build-san.sh  # asserts stay on (no NDEBUG): a failed assert is a finding too

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_stack_use_after_return=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=()
for target in "${targets[@]}"; do
  corpus=build-san/corpus/$target
  findings=build-san/findings/$target
  rm -rf "$corpus" "$findings"
  mkdir -p "$corpus" "$findings"
  cp fuzz/corpus/"$target"/* "$corpus"/
  log=build-san/findings/$target.log
  echo "fuzz: $target for ${seconds} s"
  if ! build-san/bin/"${target}"_fuzzer -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb="$rss_mb" \
    -artifact_prefix="$findings"/ -print_final_stats=1 "$corpus" > "$log" 2>&1; then
    failed+=("$target")
    grep -E "ERROR|SUMMARY|runtime error|Test unit written" "$log" | head -20 >&2 || true
    echo "fuzz: $target FAILED, log: $log, inputs: $findings/" >&2
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$log" | tr '\n' ' ' || true
  echo
done
if ((${#failed[@]} > 0)); then
  echo "fuzz: findings in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets ran ${seconds} s each without a finding"
