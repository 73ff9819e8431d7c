#!/usr/bin/env bash
# Configures (once) and builds the default preset. Extra arguments go to `cmake --build`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if [[ ! -f build/default/CMakeCache.txt ]]; then
  cmake --preset default
fi
cmake --build --preset default "$@"
