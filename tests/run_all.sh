#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: the Rust test suite (unit, closed-form,
# invariant, paper, CLI and in-process FMU tests), then the packaged FMUs (release, glibc 2.17
# floor, built by build/fmu.sh) through dlopen, FMPy
# and libcosimpy (pytest in .venv with pinned packages); the drive FMU likewise, and the
# drive + gearbox co-simulation scenarios (libcosimpy, fmucontainer + FMPy). Exits non-zero when any test fails,
# and when pytest collected no test; pytest lists each skipped test with its reason (-rs).
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="$(cargo metadata --format-version 1 --no-deps \
    | python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')"

# The FMUs as they ship: release libraries linked for the glibc 2.17 floor, stripped
# (build/fmu.sh; the dlopen, thread, glibc, FMPy and libcosim tests run these). The Rust tests
# themselves build in the dev profile (optimised numerics, debug assertions on).
fmus="$(bash build/fmu.sh)"
fmu="$(echo "$fmus" | tail -2 | head -1)"
drive_fmu="$(echo "$fmus" | tail -1)"
# the FMI 3.0 archives of the same libraries (the two lines before)
fmu3="$(echo "$fmus" | tail -4 | head -1)"
drive_fmu3="$(echo "$fmus" | tail -3 | head -1)"
# the release command-line tools of the same build (its first two lines): the Python tests'
# references (the Rust tests build and run the dev-profile ones)
cli="$(echo "$fmus" | head -1)"
drive_cli="$(echo "$fmus" | head -2 | tail -1)"
# the FMUs of the two example system files of named items, packed by the same release CLI from
# the release library beside it (the Python FMU tests run on them too)
system_fmus="" system_fmus3=""
for f in reducer three_stage; do
    paths="$("$cli" fmu --config "systems/$f.toml" --out "$target_dir/fmu/systems")"
    system_fmus="$system_fmus${system_fmus:+:}$(echo "$paths" | sed -n 1p)"
    system_fmus3="$system_fmus3${system_fmus3:+:}$(echo "$paths" | sed -n 2p)"
done
# Zig (from build/fmu.sh's venv) makes the foreign-platform libraries of the packer test
export ZIG="$target_dir/zig-venv/bin/python-zig"

# the dev-profile libraries and tools beside the test executables (the packer and system-file
# FMU tests pack target/debug/libgearbox.so; the test build compiles the same crates)
cargo build --lib --bin gearbox 2>&1
cargo build -p dc-motor-drive --lib --bin drive-simulate 2>&1
GEARBOX_FMU="$fmu" GEARBOX_FMU3="$fmu3" cargo test --all-targets 2>&1
# the state tables, the bad arguments, the random call sequences, the two ABIs and the
# in-process runs of both standards on the FMUs of those two system files (their cases of the
# paper's own rows and numbers print why they skip).
for f in reducer three_stage; do
    GEARBOX_SYSTEM="systems/$f.toml" cargo test --test fmi_state_table --test fmu_bad_arguments \
        --test fmi_sequences --test fmi_both_standards --test fmu_inprocess 2>&1
done
# the workspace's other packages: the FMI layer and the drive FMU
DRIVE_FMU="$drive_fmu" DRIVE_FMU3="$drive_fmu3" cargo test -p fmi-cs -p dc-motor-drive --all-targets 2>&1

# the cross-check with ROSS (its own venv, pinned): the single-stage reducer's first ten natural
# frequencies built there from the same elements
bash tests/ross/run.sh "$cli"

bash tests/python/venv.sh
set +e
GEARBOX_FMU="$fmu" DRIVE_FMU="$drive_fmu" GEARBOX_FMU3="$fmu3" DRIVE_FMU3="$drive_fmu3" GEARBOX_CLI="$cli" \
    DRIVE_CLI="$drive_cli" GEARBOX_SYSTEM_FMUS="$system_fmus" GEARBOX_SYSTEM_FMUS3="$system_fmus3" \
    .venv/bin/python -m pytest tests/python -q -rs -p no:cacheprovider
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
    echo "pytest collected no test: failing" >&2
    exit 1
fi
exit "$rc"
