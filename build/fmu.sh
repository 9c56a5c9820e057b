#!/usr/bin/env bash
# Builds the FMU: <target>/fmu/TwoStageGearbox.fmu (target = $CARGO_TARGET_DIR or ./target)
# from the release cdylib, and prints its path on the last line.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --lib --bin package-fmu >&2
cargo run --quiet --release --bin package-fmu -- "$@"
