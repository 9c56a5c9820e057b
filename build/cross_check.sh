#!/usr/bin/env bash
# Generates the FMI cross-check package (modelica/fmi-cross-check layout, rules 4.1) of every
# model in build/cross_check.py's MODELS from the release builds: the FMUs (build/fmu.sh) and
# the tools that compute the independent references (the gearbox CLI, the drive crate's
# drive-simulate). Default output: out/cross-check.
#   bash build/cross_check.sh [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"
fmus="$(bash build/fmu.sh | tail -n 2)"
fmu="$(echo "$fmus" | head -n 1)"
drive_fmu="$(echo "$fmus" | tail -n 1)"
cargo build --release --bin gearbox >&2
cargo build --release -p dc-motor-drive --bin drive-simulate >&2
bash tests/python/venv.sh
.venv/bin/python build/cross_check.py --fmu "TwoStageGearbox=$fmu" \
    --fmu "DcMotorDrive=$drive_fmu" --cli "$target_dir/release/gearbox" \
    --drive-cli "$target_dir/release/drive-simulate" "$@"
