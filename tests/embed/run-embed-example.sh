#!/usr/bin/env bash
# Installs dermis from BUILD_DIR into a scratch prefix, builds examples/embed against the
# installed package (find_package(dermis)) and runs it: the embedding contract, end to end.
#   tests/embed/run-embed-example.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
work="$build/test-output/embed"
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/dermis/dermisConfig.cmake"
test -f "$work/prefix/include/dermis/render/Renderer.h"
test -f "$work/prefix/include/dermis/shaders/limits.h"
cmake -S "$src/examples/embed" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
out=$("$work/build/dermis_embed" "$work/embed.png")
echo "$out"
test -s "$work/embed.png"
# The centre of the dome is lit skin: red above green above blue, not the black background.
read -r r g b <<< "$(echo "$out" | sed -n 's/.*centre pixel \([0-9]*\) \([0-9]*\) \([0-9]*\).*/\1 \2 \3/p')"
if [ -z "${r:-}" ] || [ "$r" -le 60 ] || [ "$r" -le "$g" ] || [ "$g" -le "$b" ]; then
    echo "embed: unexpected centre pixel '${r:-?} ${g:-?} ${b:-?}'" >&2
    exit 1
fi
echo "embed: installed package found, example built and rendered"
