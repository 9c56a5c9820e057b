#!/usr/bin/env bash
# Builds both FMUs from the release cdylibs: <target>/fmu/TwoStageGearbox.fmu and
# <target>/fmu/DcMotorDrive.fmu (target = $CARGO_TARGET_DIR or ./target), and prints their
# paths on the last two lines (gearbox, then drive). Arguments go to the gearbox's packer.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --lib --bin package-fmu >&2
cargo build --release -p dc-motor-drive --lib --bin package-drive-fmu >&2
cargo run --quiet --release --bin package-fmu -- "$@"
cargo run --quiet --release -p dc-motor-drive --bin package-drive-fmu
