#!/usr/bin/env bash
# Soak run of the gearbox FMU through its C API (tests/valgrind/harness.c): SECONDS of simulated
# time (default 600 = 10 minutes) in 1 ms communication steps at the default operating point
# (500 rpm, 100 N m), every Real output read and checked finite after every step, the maximum
# |mesh force| bounded (1e5 N); prints wall time, max |mesh force| and the RSS before/after.
#
#   bash scripts/soak.sh [SECONDS=600] [LIB=release cdylib]
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-target}
seconds=${1:-600}
lib=${2:-}
if [ -z "$lib" ]; then
    cargo build --release --lib >&2
    lib=$CARGO_TARGET_DIR/release/libgearbox.so
fi
source tests/valgrind/common.sh
start=$(date +%s)
"$HARNESS" "$lib" "$GUID" "$VRS" soak "$seconds"
echo "total wall time $(( $(date +%s) - start )) s"
