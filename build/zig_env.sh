#!/usr/bin/env bash
# Creates (or reuses) <target>/zig-venv with the pinned ziglang and cargo-zigbuild of
# build/zig-requirements.txt (PyPI); reinstalls when the pins change. Prints the venv's bin
# directory (put it first on PATH: cargo-zigbuild finds zig through the venv's python).
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-$PWD/target}"
venv="$target_dir/zig-venv"
req=build/zig-requirements.txt
if [ ! -x "$venv/bin/cargo-zigbuild" ] || ! cmp -s "$req" "$venv/requirements.installed"; then
    rm -rf "$venv"
    mkdir -p "$target_dir"
    if ! python3 -m venv "$venv" >/dev/null 2>&1; then
        rm -rf "$venv"
        python3 -m pip install --quiet --user virtualenv \
            || python3 -m pip install --quiet --user --break-system-packages virtualenv
        python3 -m virtualenv --quiet "$venv"
    fi
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$req" >&2
    cp "$req" "$venv/requirements.installed"
fi
echo "$venv/bin"
