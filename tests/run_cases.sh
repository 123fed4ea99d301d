#!/bin/sh
# tests/run_cases.sh FCSIM -- data-driven CLI cases.
#
# Each folder tests/cases/NAME/ is one case, run in a scratch copy of that
# folder.  It holds either
#   case.sh   shell lines using the helpers below, or
#   args + exit + message   a bad-input case: `fcsim $(cat args)` must
#             exit with the code in `exit`, print a message containing each
#             line of `message` on stderr, print nothing on stdout and leave
#             no steps file (steps.csv) or temporary file behind.
# Helpers: run ARGS | exit_is N | stdout_has TEXT | stderr_has TEXT |
#   json_is KEY VALUE RELTOL | csv_is FILE ROW COLUMN VALUE RELTOL |
#   no_file PATH | same_bytes A B | golden FILE GOLDEN
# $FIX is tests/fixtures (also linked as ./fix), $ROOT the repository,
# $FCSIM the binary.
# The last line of the output is "N passed, M failed".
ROOT=$(cd "$(dirname "$0")/.." && pwd)
FCSIM=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
FIX=$ROOT/tests/fixtures
FCSIM_WRAP=${FCSIM_WRAP:-}
export ROOT FCSIM FIX FCSIM_WRAP
passed=0
failed=0

fail() { echo "FAIL case/$name: $*"; case_ok=0; }

run() {
    $FCSIM_WRAP "$FCSIM" "$@" >"$W/.out" 2>"$W/.err"
    rc=$?
}
exit_is() { [ "$rc" -eq "$1" ] || fail "exit $rc, want $1; stderr: $(head -c 300 "$W/.err")"; }
stdout_has() { grep -qF -- "$1" "$W/.out" || fail "stdout lacks '$1'"; }
stderr_has() { grep -qF -- "$1" "$W/.err" || fail "stderr lacks '$1': $(head -c 300 "$W/.err")"; }
stdout_empty() { [ ! -s "$W/.out" ] || fail "stdout is not empty"; }

# |got - want| <= tol * max(|want|, 1e-300)
near() {
    awk -v g="$1" -v w="$2" -v t="$3" 'BEGIN {
        d = g - w; if (d < 0) d = -d; s = w < 0 ? -w : w; if (s < 1e-300) s = 1e-300
        exit !(g != "" && d <= t * s) }'
}
json_is() {
    got=$(sed -n "s/^ *\"$1\": \([^,]*\),\{0,1\}$/\1/p" "$W/.out" | head -n 1)
    near "$got" "$2" "$3" || fail "json $1 = '$got', want $2 (rel. tol. $3)"
}
csv_is() {
    got=$(awk -F, -v row="$2" -v col="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
        !/^#/ && ++n == row { print $c; exit }' "$W/$1")
    near "$got" "$4" "$5" || fail "$1 row $2 $3 = '$got', want $4 (rel. tol. $5)"
}
no_file() {
    [ ! -e "$W/$1" ] || fail "$1 exists"
    ls -a "$W" | grep -q '^\.fcsim-' && fail "a temporary .fcsim-* file was left"
    return 0
}
same_bytes() { cmp -s "$W/$1" "$2" || fail "$1 differs from $2"; }
golden() { cmp -s "$W/$1" "$2" || fail "$1 differs from $2: $(diff "$W/$1" "$2" | head -5)"; }

for dir in "$ROOT"/tests/cases/*/; do
    name=$(basename "$dir")
    W=$(mktemp -d)
    cp -R "$dir". "$W/"
    ln -s "$FIX" "$W/fix"   # ini files in cases reach the fixtures as fix/...
    case_ok=1
    if [ -f "$W/case.sh" ]; then
        (cd "$W" && . ./case.sh) >"$W/.log" 2>&1
        grep -q '^FAIL' "$W/.log" && case_ok=0
        grep '^FAIL' "$W/.log"
        [ -s "$W/.log" ] && [ "$case_ok" -eq 1 ] && grep -v '^FAIL' "$W/.log" | head -3
    elif [ -f "$W/args" ]; then
        (cd "$W" && eval "run $(cat args)"
         exit_is "$(cat exit)"
         while IFS= read -r m; do [ -n "$m" ] && stderr_has "$m"; done <message
         stdout_empty
         no_file steps.csv) >"$W/.log" 2>&1
        grep -q '^FAIL' "$W/.log" && case_ok=0
        grep '^FAIL' "$W/.log"
    else
        fail "no case.sh or args"
    fi
    if [ "$case_ok" -eq 1 ]; then
        passed=$((passed + 1))
        echo "ok   case/$name"
    else
        failed=$((failed + 1))
    fi
    rm -rf "$W"
done
echo "$passed passed, $failed failed"
