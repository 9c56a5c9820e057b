#!/usr/bin/env bash
# Creates (or reuses) .venv at the repository root with the pinned packages of
# tests/python/requirements.txt; reinstalls when the requirements change. Falls back to
# virtualenv (from PyPI) where the interpreter lacks the venv module (Debian without
# python3-venv).
set -euo pipefail
cd "$(dirname "$0")/../.."
req=tests/python/requirements.txt
if [ ! -x .venv/bin/python ] || ! cmp -s "$req" .venv/requirements.installed; then
    rm -rf .venv
    if ! python3 -m venv .venv >/dev/null 2>&1; then
        rm -rf .venv
        python3 -m pip install --quiet --user virtualenv \
            || python3 -m pip install --quiet --user --break-system-packages virtualenv
        python3 -m virtualenv --quiet .venv
    fi
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -r "$req"
    cp "$req" .venv/requirements.installed
fi
