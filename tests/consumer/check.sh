#!/usr/bin/env bash
# Installs flexbeam from the build tree into a temporary prefix, builds the
# consumer project against it in Release and runs it.
# Usage: check.sh BUILD_DIR SOURCE_DIR [FLAGS]
# FLAGS (compile and link, e.g. the sanitizer flags of a FLEXBEAM_SANITIZE
# build, whose installed libraries need the sanitizer runtimes) are optional.
set -euo pipefail
build="$1"; src="$2"; flags="${3:-}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > /dev/null
cmake --build "$work/build" > /dev/null
"$work/build/consumer"
"$work/build/model_consumer"
