#!/usr/bin/env bash
# Installs what is missing, builds, and runs symhex on a bundled example (the README's first command).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${SYMHEX_BUILD_DIR:-$here/build}
"$here/scripts/setup.sh" "$build"
out="$build/quickstart"
rm -rf "$out"
echo "== symhex info (the bundled axisymmetric stack: shaft, sleeve, disc)"
"$build/bin/symhex" info "$build/examples/stack.obj" --out "$out/info"
echo "== symhex mesh"
"$build/bin/symhex" mesh "$build/examples/stack.obj" --format vtu,msh,inp --out "$out"
echo "quickstart: outputs in $out: $(cd "$out" && ls | tr '\n' ' ')"
