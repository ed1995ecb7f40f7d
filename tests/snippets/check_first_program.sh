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
"$(dirname "${BASH_SOURCE[0]}")/../consumer/build_against_install.sh" \
    "$build" "$src" "$work" "$flags"
/usr/bin/python3 "$check" "$readme" --output first_program "$work/build/first_program"
