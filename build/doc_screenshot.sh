#!/usr/bin/env bash
# Renders an FMU's documentation/index.html in headless Chromium to a PNG, as a reader's browser
# shows it: bash build/doc_screenshot.sh [FMU] [PNG] (defaults: <target>/fmu/TwoStageGearbox.fmu,
# <target>/doc/TwoStageGearbox-documentation.png). Installs chromium with apt-get when missing
# (root, Debian). Prints the PNG's path.
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir="${CARGO_TARGET_DIR:-target}"
fmu="${1:-$target_dir/fmu/TwoStageGearbox.fmu}"
png="${2:-$target_dir/doc/$(basename "$fmu" .fmu)-documentation.png}"
if ! command -v chromium >/dev/null 2>&1; then
    apt-get update -qq >&2 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >&2
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extract("documentation/index.html", sys.argv[2])' "$fmu" "$work"
mkdir -p "$(dirname "$png")"
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1280,5200 \
    --screenshot="$(realpath -m "$png")" "file://$work/documentation/index.html" >&2 2>/dev/null
echo "$png"
