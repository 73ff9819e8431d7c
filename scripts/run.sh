#!/usr/bin/env bash
# The README's run command: installs what is missing, builds, and starts the operator GUI on the
# simulated hand. Arguments go to the program (e.g. --demo spin, --lang ja). Without a display it
# says so and shows the headless demo instead.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
bin="$root/build/default/app"
gui="$bin/gui/ballcloth"

if [[ -x "$gui" && -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec "$gui" --simulated "$@"
fi
if [[ -x "$gui" ]]; then
  echo "run.sh: no display (DISPLAY and WAYLAND_DISPLAY are unset), so the GUI cannot open a window."
  echo "run.sh: on a desktop, run this again there; over ssh, use 'ssh -X'; or: xvfb-run -a $gui --simulated --quit-after 5 --screenshot shot.png"
else
  echo "run.sh: the GUI was not built (BALLCLOTH_BUILD_GUI=OFF)."
fi
echo "run.sh: the headless demo on the bench parameters (a=75, A=150, R=30 mm):"
echo
"$bin/cli/ballcloth-cli" fit --a 75 --A 150 --R 30
echo
k="$("$bin/cli/ballcloth-cli" fit --a 75 --A 150 --R 30 --json | sed -E 's/.*"k": *([-0-9.eE+]+).*/\1/')"
"$bin/cli/ballcloth-cli" plan-rotation --R 30 --k "$k" --omega-deg 30 --f 0.5 --cycles 4
