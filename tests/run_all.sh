#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: the Rust test suite (unit, closed-form,
# invariant, paper, CLI tests). Exits non-zero when any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --all-targets 2>&1
