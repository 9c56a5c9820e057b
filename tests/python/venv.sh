#!/usr/bin/env bash
# Creates (or reuses) .venv at the repository root with the pinned packages of
# tests/python/requirements.txt; reinstalls when the requirements change.
set -euo pipefail
cd "$(dirname "$0")/../.."
req=tests/python/requirements.txt
if [ ! -x .venv/bin/python ] || ! cmp -s "$req" .venv/requirements.installed; then
    python3 -m venv .venv
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -r "$req"
    cp "$req" .venv/requirements.installed
fi
