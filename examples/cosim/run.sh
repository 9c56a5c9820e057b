#!/usr/bin/env bash
# One command: builds both FMUs (release), the pinned venv, then the co-simulation scenarios of
# examples/cosim/drivetrain.py (1 s simulated per run, both hosts, constant and fan load, the
# speed-driven comparison, the communication-step study, the braking scenario) with plots in
# out/cosim/. Extra arguments go to drivetrain.py (e.g. --stop 2 --out DIR, --scenario braking).
set -euo pipefail
cd "$(dirname "$0")/../.."
mapfile -t fmus < <(bash build/fmu.sh | tail -n 2)
bash tests/python/venv.sh
.venv/bin/python examples/cosim/drivetrain.py --gearbox "${fmus[0]}" --drive "${fmus[1]}" "$@"
