#!/usr/bin/env bash
# Installs flexbeam from a build tree into WORK/prefix and builds a project
# that finds it with find_package(flexbeam) in Release, in WORK/build: what a
# downstream user does. Shared by consumer/check.sh and
# snippets/check_first_program.sh.
# Usage: build_against_install.sh BUILD_DIR SOURCE_DIR WORK [FLAGS]
# FLAGS (compile and link, e.g. the sanitizer flags of a FLEXBEAM_SANITIZE
# build, whose installed libraries need the sanitizer runtimes) are optional.
set -euo pipefail
build="$1"; src="$2"; work="$3"; flags="${4:-}"
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > /dev/null
cmake --build "$work/build" > /dev/null
