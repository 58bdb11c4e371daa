#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (the README's second command).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${SYMHEX_BUILD_DIR:-$here/build}
"$here/scripts/setup.sh" "$build"
cd "$build"
ctest --output-on-failure -j"${SYMHEX_JOBS:-2}" --timeout 1800
