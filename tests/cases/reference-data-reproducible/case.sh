# the committed fuel map is exactly what its derivation script writes with
# the k in its own header, and the calibration script finds that k again
D="$ROOT/data/tmsn-alf-3500"
k=$(sed -n 's/^#   (173.56 Nm) extending the 600-700 kPa slope, and the CALIBRATED part-load pivot k = \(.*\):$/\1/p' "$D/fuel_map.csv")
[ -n "$k" ] || fail "fuel_map.csv names no k"
(cd "$ROOT" && awk -v k="$k" -f data/tmsn-alf-3500/fuel_map.awk \
    data/sources/fuel_map_synth_tumosan3dn_from_ci37.csv) >map.csv
same_bytes map.csv "$D/fuel_map.csv"
sh "$D/calibrate.sh" "$FCSIM" >cal.txt
grep -q "^k = $k:" cal.txt || fail "calibrate.sh finds $(head -c 40 cal.txt), not k = $k"
