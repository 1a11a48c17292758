#!/bin/sh
# Prints, for each artifact of a target, the invariant it breaks (the panic
# message's first line) or the kind of failure (timeout, OOM, stack overflow).
# Usage: fuzz/classify.sh TARGET [FILE...]   (from the repository root)
t=$1; shift
bin=fuzz/target/x86_64-unknown-linux-gnu/release/$t
files=${*:-fuzz/artifacts/$t/*}
for f in $files; do
    out=$(timeout 20 "$bin" -rss_limit_mb=2048 -timeout=10 "$f" 2>&1)
    what=$(printf '%s\n' "$out" | grep -m1 -A1 "panicked at" | tail -n1)
    [ -z "$what" ] && what=$(printf '%s\n' "$out" | grep -m1 -oE "stack-overflow|timeout|out-of-memory|deadly signal|AddressSanitizer: [a-z-]+")
    [ -z "$what" ] && what="(no failure on rerun)"
    printf '%s\t%s\t%s\n' "$(basename "$f")" "$(wc -c < "$f")" "$what"
done
