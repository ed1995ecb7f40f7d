#!/usr/bin/env bash
# Installs the Debian packages flexbeam needs, only those that are missing.
# Used by ./tests/run.sh and ./validation/run.sh. Nothing else is downloaded.
# Usage: install-deps.sh [--fuzz]
set -euo pipefail
# xvfb and x11-apps (xwd): the test that opens the Visualizer on a virtual
# X display and checks a screenshot. doxygen: the docs target and its test
# (optional for a build: without it there is no docs target). slurm-wlm and
# munge: the test that runs a sweep as a job array on a single-node Slurm
# cluster started on this machine (tests/slurm/), and the validation's
# measurement of the scheduler's cost per job.
# nlohmann-json3-dev: the JSON files (sweep results, shards, validation outputs).
packages=(cmake make g++ libsimbody-dev libeigen3-dev libgtest-dev libbenchmark-dev
          nlohmann-json3-dev python3 python3-numpy python3-matplotlib xvfb x11-apps doxygen
          slurm-wlm munge)
# --fuzz: also clang and its runtime libraries (libFuzzer), for the fuzz
# targets of the file readers (tests/fuzz/); not needed by the suite.
if [ "${1:-}" = "--fuzz" ]; then
    packages+=(clang libclang-rt-14-dev)
fi
missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "flexbeam: installing missing Debian packages: ${missing[*]}"
    if [ "$(id -u)" -ne 0 ]; then
        echo "flexbeam: not root; install them with: sudo apt-get install ${missing[*]}" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
