#!/usr/bin/env bash
# The README's first program as a new user meets it: installs flexbeam from
# the build tree into a temporary prefix, builds the README's main.cpp with
# the README's CMakeLists.txt (find_package) in Release, runs it and compares
# what it prints with the block the README quotes.
# Usage: check_first_program.sh BUILD_DIR PROGRAM_DIR README check_snippets.py [FLAGS]
# FLAGS (compile and link: the sanitizer flags of a FLEXBEAM_SANITIZE build,
# whose installed libraries need the sanitizer runtimes) are optional.
set -euo pipefail
build="$1"; src="$2"; readme="$3"; check="$4"; flags="${5:-}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > /dev/null
cmake --build "$work/build" > /dev/null
/usr/bin/python3 "$check" "$readme" --output first_program "$work/build/first_program"
