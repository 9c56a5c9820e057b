#!/usr/bin/env bash
# Writes <target>/ssp/Drivetrain.ssp (target = $CARGO_TARGET_DIR or ./target): the drive +
# gearbox run-up as an SSP 1.0 package with both FMUs (build/ssp.py). Packs the FMUs of
# <target>/fmu/ (build them with bash build/fmu.sh first); prints the archive's path.
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"
python3 build/ssp.py --gearbox "$target_dir/fmu/TwoStageGearbox.fmu" \
    --drive "$target_dir/fmu/DcMotorDrive.fmu" --out "$target_dir/ssp/Drivetrain.ssp"
