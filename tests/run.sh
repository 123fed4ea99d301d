#!/bin/sh
# tests/run.sh BUILD -- run the unit tests, the CLI cases and the replay of
# the fuzz corpora and crashers; the last line of the output is
# "N passed, M failed" over all of them.
build=${1:-build}
passed=0
failed=0

# stage LABEL COMMAND...: run it, show its lines, add its final
# "N passed, M failed" (a crash without that line counts as one failure)
stage() {
    label=$1
    shift
    out=$("$@" 2>&1)
    rc=$?
    printf '%s\n' "$out" | sed '$d'
    set -- $(printf '%s\n' "$out" | tail -n 1 | sed 's/^[^0-9]*//')
    p=${1:-0} f=${3:-1}
    case "$p$f" in *[!0-9]*) p=0 f=1 ;; esac
    [ "$rc" -ne 0 ] && [ "$f" -eq 0 ] && f=1
    echo "$label: $p passed, $f failed"
    passed=$((passed + p))
    failed=$((failed + f))
}

stage unit "$build/unit_tests"
stage cases sh tests/run_cases.sh "$build/fcsim"
stage fuzz-replay "$build/fuzz_replay" tests/fuzz
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
