#!/usr/bin/env bash
# The README's run command: installs what is missing, builds the programs it starts, and starts the
# operator GUI on the simulated hand. Arguments go to the program (e.g. --demo spin, --lang ja).
# Without a display it says so and shows the headless demo instead.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
# Only what this starts: the GUI and ballcloth-cli, which the GUI's Experiments tab runs and the
# headless demo below uses (scripts/test.sh builds everything, the tests included).
targets=(ballcloth-cli ballcloth)
cache="$root/build/default/CMakeCache.txt"
if [[ -f "$cache" ]] && grep -q '^BALLCLOTH_BUILD_GUI:BOOL=OFF' "$cache"; then
  targets=(ballcloth-cli)
fi
"$root/scripts/build.sh" --target "${targets[@]}"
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
cli="$bin/cli/ballcloth-cli"
echo "run.sh: the headless demo on the bench parameters (a=75, A=150, R=30 mm):"
echo
"$cli" fit --a 75 --A 150 --R 30
echo
k="$("$cli" fit --a 75 --A 150 --R 30 --json | grep -oE '"k": *[-+0-9.eE]+' | grep -oE '[-+0-9.eE]+$')"
# docs/model.md's worked example, the default everywhere: 10 deg/s at 0.5 Hz, 80 deg in four cycles.
"$cli" plan-rotation --R 30 --k "$k" --omega-deg 10 --f 0.5 --cycles 4
echo
echo "run.sh: the four cycles (8 s) of that spin on the simulated hand, recorded under ./ballcloth-sessions:"
"$cli" run --simulated --spin-deg-s 10 --f 0.5 --seconds 8 --time-scale 0
