#!/bin/bash
# The layers' include rule can fail: in a copy of the source tree, a model
# file that includes <Simbody.h>, a model file that includes the Simbody
# layer's Beam.h and a Simbody-layer file that includes the run tools are
# each reported with the file, the line and the rule, and the check exits 1;
# the tree as it is passes. Usage: check_layers_selftest.sh SOURCE_DIR
set -u
src="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
if ! sh "$src/check_layers.sh" "$src" > "$dir/real.log"; then
    echo "FAIL: the source tree breaks its own layers"; cat "$dir/real.log"; fail=1
fi
# broken EDIT FILE PATTERN: a copy with EDIT appended to FILE must fail with PATTERN.
broken() {
    rm -rf "$dir/src"
    cp -r "$src" "$dir/src"
    printf '%s\n' "$1" >> "$dir/src/$2"
    if sh "$dir/src/check_layers.sh" "$dir/src" > "$dir/b.log"; then
        echo "FAIL: '$1' in $2 passed the check"; fail=1
    elif ! grep -qF "$3" "$dir/b.log"; then
        echo "FAIL: the report of '$1' in $2 lacks '$3'"; cat "$dir/b.log"; fail=1
    fi
}
broken '#include <Simbody.h>' flexbeam/model/BeamModel.cpp \
    "flexbeam/model/BeamModel.cpp:"
broken '#include <Simbody.h>' flexbeam/model/BeamModel.cpp \
    "the model layer (flexbeam/model) must not include Simbody"
broken '#include "flexbeam/simbody/Beam.h"' flexbeam/model/SectionProfile.h \
    "the model layer must not include a header of a layer above it"
broken '#include "flexbeam/runs/Sweep.h"' flexbeam/simbody/Coupling.cpp \
    "the Simbody layer (flexbeam/simbody) must not include the layers built on it"
[ "$fail" -eq 0 ] && echo "layer check self-test passed"
exit "$fail"
