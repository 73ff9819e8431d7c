#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test (unit,
# integration and the GUI tests, under Xvfb when there is no display).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cd "$root"
if [[ -z "${DISPLAY:-}" ]]; then
  # -noreset: by default Xvfb resets when its last client leaves and refuses the next one for a
  # moment; the GUI test processes connect one after another.
  exec xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --preset default "$@"
fi
exec ctest --preset default "$@"
