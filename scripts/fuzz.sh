#!/usr/bin/env bash
# Runs the cargo-fuzz targets of fuzz/ one after the other, single process each (libFuzzer's
# default, = -jobs=1), for a fixed time, and prints libFuzzer's final statistics.
#
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET=600] [TARGET...]
#   targets: fmi_calls (FMI call sequences), fmu_state (FMU state deserialisation on arbitrary
#   bytes), both through FMI 2.0 or FMI 3.0 as the first byte of an input says
#   (tests/support/fuzz_inputs.rs); config_toml (TOML configuration parser, validator and model
#   build)
#
# Needs the nightly toolchain and cargo-fuzz (`cargo install cargo-fuzz`). Corpora grow in
# fuzz/corpus/<target> (seeded from fuzz/seeds/<target>), logs go to fuzz/logs/<target>.log,
# a finding to fuzz/artifacts/<target>/ (reproduce: cargo +nightly fuzz run <target> <file>).
# FUZZ_TARGET_DIR overrides the build directory (default fuzz/target).
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fmi_calls fmu_state config_toml)
tdir=${FUZZ_TARGET_DIR:-fuzz/target}
mkdir -p fuzz/logs
for t in "${targets[@]}"; do
    mkdir -p "fuzz/corpus/$t"
    seeds=()
    [ -d "fuzz/seeds/$t" ] && seeds=("fuzz/seeds/$t")
    echo "== $t: ${secs} s ($(date -u +%H:%M:%S) UTC)"
    # room for the seeds (serialised states of an initialised instance, the default
    # configuration): twice the largest, at least 4096 bytes
    largest=0
    [ ${#seeds[@]} -gt 0 ] && largest=$(find "${seeds[@]}" -type f -printf '%s\n' | sort -n | tail -1)
    max_len=$(( 2 * largest > 4096 ? 2 * largest : 4096 ))
    start=$(date +%s)
    rc=0
    cargo +nightly fuzz run --target-dir "$tdir" "$t" "fuzz/corpus/$t" "${seeds[@]}" -- \
        -max_total_time="$secs" -timeout=120 -rss_limit_mb=4096 -max_len="$max_len" -len_control=0 \
        -print_final_stats=1 >"fuzz/logs/$t.log" 2>&1 || rc=$?
    end=$(date +%s)
    grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb|stat::new_units_added)|^Done|ERROR|SUMMARY" "fuzz/logs/$t.log" || true
    echo "== $t: exit $rc after $(( (end - start) / 60 )) min $(( (end - start) % 60 )) s, corpus $(ls "fuzz/corpus/$t" | wc -l) inputs"
    [ "$rc" -eq 0 ] || { echo "finding: see fuzz/logs/$t.log and fuzz/artifacts/$t/"; exit "$rc"; }
done
