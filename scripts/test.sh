#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test (unit,
# integration and the GUI tests, under Xvfb when there is no display), then builds every fuzz
# target (the fuzz preset: clang + libFuzzer) and runs each for a few seconds on its seeds, so that
# no build path the README offers stops building unnoticed.
#
# Arguments go to ctest (e.g. -R Spin, -L unit); then only those tests run, without the fuzzers.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cd "$root"
status=0
if [[ -z "${DISPLAY:-}" ]]; then
  # -noreset: by default Xvfb resets when its last client leaves and refuses the next one for a
  # moment; the GUI test processes connect one after another.
  xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --preset default "$@" || status=$?
else
  ctest --preset default "$@" || status=$?
fi
if [[ $# -eq 0 ]]; then
  "$root/scripts/fuzz.sh" 5 || status=1
fi
exit "$status"
