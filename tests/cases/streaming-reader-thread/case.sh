# A cycle file of 8 MiB or more is read on a second thread (src/rowpipe.c).
# Its summary has the same bytes as the in-memory run's (fcsim sweep loads
# the cycle, then runs it on one thread), and an error far into it is
# reported at its line and column, with nothing written.
V="$ROOT/data/tmsn-alf-3500/vehicle.ini"
run cycle vdi2198 --duration-s 75000 -o big.csv
exit_is 0
run big.csv "$V" --format csv
exit_is 0
tail -n 1 "$W/.out" >"$W/piped.csv"
run sweep big.csv "$V" --vary vehicle.mass_kg=8510 --no-header
exit_is 0
cut -d, -f2- "$W/.out" >"$W/memory.csv"
same_bytes piped.csv "$W/memory.csv"
stdout_has ",300000,"
# line 250 020 (of 300 014) gets a letter in its speed
awk 'NR == 250020 { sub(/,/, ",x") } { print }' "$W/big.csv" >"$W/bad.csv"
run bad.csv "$V" -o steps.csv
exit_is 3
stderr_has "bad.csv:250020:"
stderr_has "speed_kmh"
no_file steps.csv
