#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset, clang) and runs each for N seconds (default 60),
# seeded from tests/fuzz/corpus/<target>/. Fails on the first crash, leak, timeout or broken
# property; the reproducer is left in build/fuzz/artifacts/. New inputs go to build/fuzz/corpus/,
# never into the committed seeds. Prints executions per second and coverage of each target.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]      e.g. scripts/fuzz.sh 10 dxl_packet_parser
set -euo pipefail

seconds="${1:-60}"
shift || true
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/fuzz"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(dxl_packet_parser witmotion_frame_parser calibration_json session_samples_csv session_manifest)
fi
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -eq 0 ]; then
  echo "fuzz.sh: SECONDS must be a positive integer, got '$seconds'" >&2
  exit 2
fi

cd "$root"
cmake --preset fuzz >/dev/null
cmake --build "$build" --target "${targets[@]/#/fuzz_}"

mkdir -p "$build/artifacts"
summary=()
status=0
for t in "${targets[@]}"; do
  seeds="$root/tests/fuzz/corpus/$t"
  work="$build/corpus/$t"
  log="$build/fuzz_$t.log"
  mkdir -p "$work"
  echo "== fuzz_$t: ${seconds}s, seeds $seeds"
  if "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -print_final_stats=1 \
      -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$build/artifacts/$t-" \
      "$work" "$seeds" >"$log" 2>&1; then
    result="ok"
  else
    result="FAILED (see $log and $build/artifacts/)"
    status=1
  fi
  done_line="$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true)"
  execs="$(grep -oE 'stat::number_of_executed_units:[[:space:]]+[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")"
  rate="$(grep -oE 'stat::average_exec_per_sec:[[:space:]]+[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")"
  cov="$(echo "$done_line" | grep -oE 'cov: [0-9]+' | grep -oE '[0-9]+' || echo "?")"
  ft="$(echo "$done_line" | grep -oE 'ft: [0-9]+' | grep -oE '[0-9]+' || echo "?")"
  corp="$(echo "$done_line" | grep -oE 'corp: [0-9]+/[0-9]+[a-zA-Z]*' | sed 's/corp: //' || echo "?")"
  summary+=("$(printf '%-24s %-8s execs %-10s exec/s %-7s cov %-5s ft %-6s corpus %s' \
    "fuzz_$t" "$result" "$execs" "$rate" "$cov" "$ft" "$corp")")
  [ "$result" = ok ] || tail -30 "$log"
done

echo
printf '%s\n' "${summary[@]}"
exit "$status"
