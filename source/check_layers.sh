#!/bin/sh
# The layers' include rule (source/DESIGN.md §7): dependencies run one way,
#   model  <-  simbody  <-  runs
#                       <-  analysis
# A file of a layer includes only headers of its own layer and of the layers
# below it; the model layer includes no Simbody or SimTK header at all.
# Usage: check_layers.sh SOURCE_DIR   (the folder holding flexbeam/)
# Prints every offending include as FILE:LINE: the include and the rule, and
# exits 1 if there is one; 0 otherwise.
src=${1:?usage: check_layers.sh SOURCE_DIR}
status=0
# check LAYER PATTERN RULE: every include line of LAYER's files matching PATTERN
# (an extended regular expression) breaks RULE.
check() {
    [ -d "$src/flexbeam/$1" ] || return 0
    hits=$(find "$src/flexbeam/$1" -name '*.h' -o -name '*.cpp' | sort |
           xargs grep -nE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($2)" 2>/dev/null)
    if [ -n "$hits" ]; then
        echo "$hits" | sed "s|^$src/||; s|\$|   <- $3|"
        status=1
    fi
}
check model 'Simbody|SimTK|simbody/|simmath|molmodel' \
    "the model layer (flexbeam/model) must not include Simbody: it is plain C++/Eigen"
check model 'flexbeam/(simbody|runs|analysis)/|flexbeam/flexbeam\.h' \
    "the model layer must not include a header of a layer above it"
check simbody 'flexbeam/(runs|analysis)/|flexbeam/flexbeam\.h' \
    "the Simbody layer (flexbeam/simbody) must not include the layers built on it"
check analysis 'flexbeam/runs/|flexbeam/flexbeam\.h' \
    "the analyses (flexbeam/analysis) must not include the tools around runs"
check runs 'flexbeam/analysis/|flexbeam/flexbeam\.h' \
    "the tools around runs (flexbeam/runs) must not include the analyses"
[ "$status" -eq 0 ] && echo "check_layers: every include follows the layers (model <- simbody <- runs, analysis)"
exit "$status"
