# `fcsim check -q`: no report, the exit status alone, and the warnings on
# stderr as a run prints them (the same lines, in the same order)
V="$ROOT/data/tmsn-alf-3500/vehicle.ini"
W17="$ROOT/tests/fixtures/vecto/vehicle.ini"
run check -q "$V"
exit_is 0
stdout_empty
counted
[ ! -s .err ] || fail "stderr is not empty: $(head -c 300 .err)"
# warnings: the 17 of the VECTO fixture, as the run's stderr has them
run check -q "$W17"
exit_is 0
stdout_empty
cp .err quiet.err
counted
[ "$(wc -l <quiet.err)" -eq 17 ] || fail "$(wc -l <quiet.err) warning lines, want 17"
run "$ROOT/tests/fixtures/vdi2198-1.7m.csv" "$W17" -q
exit_is 0
counted
cmp -s quiet.err .err || fail "check -q's warnings differ from the run's: $(diff quiet.err .err | head -4)"
run check "$W17"
exit_is 0
stdout_has 'Warnings: 17'
# an error: the message on stderr, nothing on stdout, exit 3
(cd "$ROOT" && awk -v k=3.084 -f data/tmsn-alf-3500/fuel_map.awk \
    data/sources/fuel_map_synth_tumosan3dn_from_ci37.csv) >fitted.csv
run check --quiet "$V" --set engine.fuel_map=fitted.csv
exit_is 3
stderr_has 'fitted.csv:52: fuel map: at 1680 rpm, 46.28 -> 69.42 Nm the marginal brake efficiency is 1.74 > 1'
stdout_empty
# -q prints no report, so a --format is a usage error
run check -q --format json "$V"
exit_is 2
stderr_has 'check: -q prints no report, so --format does nothing; give one of them'
stdout_empty
