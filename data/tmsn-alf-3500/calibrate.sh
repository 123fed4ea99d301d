#!/bin/sh
# calibrate.sh [FCSIM] -- fit the fuel map's part-load pivot k (the one
# calibrated input of the reference truck) so that the article-scope run
# reproduces the article's model: 3.93699 L in 3600 s (its Figure 35).
# Bisection on k in [1, 6]; prints k, the fuel and the residual, and writes
# nothing: regenerate the map with the printed command.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
fcsim=${1:-$root/build/fcsim}
target=3.93699
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fuel() { # fuel() K -> litres of the article-scope run
    awk -v k="$1" -f "$here/fuel_map.awk" \
        "$root/data/sources/fuel_map_synth_tumosan3dn_from_ci37.csv" >"$tmp/fm.csv"
    "$fcsim" "$root/cycles/vdi2198.csv" "$here/article-scope.ini" \
        --set engine.fuel_map="$tmp/fm.csv" --format csv --no-header | cut -d, -f4
}
lo=1 hi=6 i=0
while [ $i -lt 30 ]; do
    mid=$(awk -v a=$lo -v b=$hi 'BEGIN { printf "%.6f", (a + b) / 2 }')
    f=$(fuel "$mid")
    if awk -v f="$f" -v t=$target 'BEGIN { exit !(f < t) }'; then lo=$mid; else hi=$mid; fi
    i=$((i + 1))
done
k=$(awk -v a=$lo -v b=$hi 'BEGIN { printf "%.3f", (a + b) / 2 }')
f=$(fuel "$k")
echo "k = $k: article scope $f L (target $target L, residual $(awk -v f="$f" -v t=$target 'BEGIN { printf "%+.3f %%", 100 * (f - t) / t }'))"
echo "regenerate: awk -v k=$k -f data/tmsn-alf-3500/fuel_map.awk data/sources/fuel_map_synth_tumosan3dn_from_ci37.csv > data/tmsn-alf-3500/fuel_map.csv"
