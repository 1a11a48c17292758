#!/bin/sh
# Runs each fuzz target in turn for SECONDS seconds (default 600), one worker,
# collecting every crash, timeout and OOM instead of stopping at the first.
# Usage: fuzz/run-all.sh [SECONDS] [TARGET...]   (from the repository root)
set -u
secs=${1:-600}
[ $# -gt 0 ] && shift
targets=${*:-toml_robot urdf_robot mjcf_robot motion_toml motion_csv codegen_robot}
for t in $targets; do
    case $t in
        urdf_robot | mjcf_robot) dict=fuzz/dict/urdf.dict ;;
        motion_csv) dict=fuzz/dict/csv.dict ;;
        *) dict=fuzz/dict/toml.dict ;;
    esac
    # The generator starts from the TOML loader's seeds.
    case $t in codegen_robot) seeds=fuzz/seeds/toml_robot ;; *) seeds=fuzz/seeds/$t ;; esac
    mkdir -p fuzz/corpus/$t
    echo "== $t: $(date -u +%H:%M:%S)"
    cargo +nightly fuzz run -O "$t" "fuzz/corpus/$t" "$seeds" -- \
        -dict="$dict" -max_len=16384 -rss_limit_mb=2048 -timeout=5 \
        -max_total_time="$secs" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
        -print_final_stats=1 > "fuzz/$t.log" 2>&1
    echo "== $t done: $(date -u +%H:%M:%S)"
done
