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
"$(dirname "${BASH_SOURCE[0]}")/build_against_install.sh" "$build" "$src" "$work" "$flags"
"$work/build/consumer"
"$work/build/model_consumer"
