#!/usr/bin/env bash
# Generates the FMI cross-check package (modelica/fmi-cross-check layout, rules 4.1) of every
# model in build/cross_check.py's MODELS from the release builds: the FMU(s) (build/fmu.sh) and
# the gearbox CLI that computes the independent reference. Default output: out/cross-check.
#   bash build/cross_check.sh [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"
fmu="$(bash build/fmu.sh | tail -n 1)"
cargo build --release --bin gearbox >&2
bash tests/python/venv.sh
.venv/bin/python build/cross_check.py --fmu "TwoStageGearbox=$fmu" \
    --cli "$target_dir/release/gearbox" "$@"
