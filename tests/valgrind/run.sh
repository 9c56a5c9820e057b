#!/usr/bin/env bash
# valgrind memcheck of the gearbox FMU's shared library through a C importer
# (tests/valgrind/harness.c): instantiate, initialise, steps, outputs, get/set FMU state,
# serialise/deserialise (and a corrupted copy), refused calls, reset, re-initialise,
# terminate, free; an instance freed uninitialised and one freed in state Error.
#
#   bash tests/valgrind/run.sh [CYCLES=3] [LIB=debug cdylib]
#
# Passes when valgrind reports no error (invalid read/write, uninitialised use) and no leak
# ("definitely lost: 0 bytes", "indirectly lost: 0 bytes"); the summary is printed.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-target}
cycles=${1:-3}
lib=${2:-}
if [ -z "$lib" ]; then
    cargo build --lib >&2
    lib=$CARGO_TARGET_DIR/debug/libgearbox.so
fi
command -v valgrind >/dev/null || { echo "valgrind not installed (apt-get install valgrind)"; exit 2; }
source tests/valgrind/common.sh
log=$CARGO_TARGET_DIR/valgrind-memcheck.log
set +e
valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite,indirect,possible \
    --errors-for-leak-kinds=definite,indirect --error-exitcode=99 --track-origins=yes \
    --log-file="$log" "$HARNESS" "$lib" "$GUID" "$VRS" cycles "$cycles"
rc=$?
set -e
grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|still reachable|in use at exit|total heap usage|Invalid|uninitialised" "$log" | sed 's/^==[0-9]*== //'
echo "valgrind exit $rc (log: $log)"
exit $rc
