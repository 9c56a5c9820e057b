#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: the Rust test suite (unit, closed-form,
# invariant, paper, CLI and in-process FMU tests), then the packaged FMU through dlopen, FMPy
# and libcosimpy (pytest in .venv with pinned packages). Exits non-zero when any test fails,
# and when pytest collected no test.
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="$(cargo metadata --format-version 1 --no-deps \
    | python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')"

# The FMU, packed from this profile's cdylib (the same code as the release one that
# build/fmu.sh packs, without a second optimised build of the whole crate).
cargo build --lib --bin package-fmu --bin gearbox 2>&1
fmu="$target_dir/fmu/TwoStageGearbox.fmu"
"$target_dir/debug/package-fmu" --lib "$target_dir/debug/libgearbox.so" --out "$fmu"

GEARBOX_FMU="$fmu" cargo test --all-targets 2>&1

bash tests/python/venv.sh
set +e
GEARBOX_FMU="$fmu" GEARBOX_CLI="$target_dir/debug/gearbox" \
    .venv/bin/python -m pytest tests/python -q -p no:cacheprovider
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
    echo "pytest collected no test: failing" >&2
    exit 1
fi
exit "$rc"
