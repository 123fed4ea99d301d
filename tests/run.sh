#!/bin/sh
# tests/run.sh BUILD -- run the unit tests and the CLI cases; the last line
# of the output is "N passed, M failed" over both.
build=${1:-build}
unit_out=$("$build/unit_tests" 2>&1)
unit_rc=$?
printf '%s\n' "$unit_out" | sed '$d'
set -- $(printf '%s\n' "$unit_out" | tail -n 1)
up=${1:-0} uf=${3:-1}
[ "$unit_rc" -ne 0 ] && [ "$uf" -eq 0 ] && uf=1   # crashed
case_out=$(sh tests/run_cases.sh "$build/fcsim" 2>&1)
printf '%s\n' "$case_out" | sed '$d'
set -- $(printf '%s\n' "$case_out" | tail -n 1)
cp=${1:-0} cf=${3:-1}
echo "$((up + cp)) passed, $((uf + cf)) failed"
[ $((uf + cf)) -eq 0 ]
