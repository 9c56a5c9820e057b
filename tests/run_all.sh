#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: the Rust test suite (unit, closed-form,
# invariant, paper, CLI and in-process FMU tests), then the packaged FMU through dlopen, FMPy
# and libcosimpy (pytest in .venv with pinned packages); the drive FMU likewise, and the
# drive + gearbox co-simulation scenarios (libcosimpy, fmucontainer + FMPy). Exits non-zero when any test fails,
# and when pytest collected no test.
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="$(cargo metadata --format-version 1 --no-deps \
    | python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')"

# The FMU, packed from this profile's cdylib (the same code as the release one that
# build/fmu.sh packs, without a second optimised build of the whole crate).
cargo build --lib --bin package-fmu --bin gearbox 2>&1
cargo build -p dc-motor-drive --lib --bin package-drive-fmu --bin drive-simulate 2>&1
fmu="$target_dir/fmu/TwoStageGearbox.fmu"
drive_fmu="$target_dir/fmu/DcMotorDrive.fmu"
"$target_dir/debug/package-fmu" --lib "$target_dir/debug/libgearbox.so" --out "$fmu"
"$target_dir/debug/package-drive-fmu" --lib "$target_dir/debug/libdc_motor_drive.so" --out "$drive_fmu"

GEARBOX_FMU="$fmu" cargo test --all-targets 2>&1
# the workspace's other packages: the FMI layer and the drive FMU
DRIVE_FMU="$drive_fmu" cargo test -p fmi2 -p dc-motor-drive --all-targets 2>&1

bash tests/python/venv.sh
set +e
GEARBOX_FMU="$fmu" DRIVE_FMU="$drive_fmu" GEARBOX_CLI="$target_dir/debug/gearbox" \
    DRIVE_CLI="$target_dir/debug/drive-simulate" .venv/bin/python -m pytest tests/python -q -p no:cacheprovider
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
    echo "pytest collected no test: failing" >&2
    exit 1
fi
exit "$rc"
