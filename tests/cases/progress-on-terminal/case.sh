# Progress on stderr only when it is a terminal (script(1) fakes one):
# percentage, rate and time left for a sweep, an uncertainty study and a
# calibration; cycle seconds and rate for a run whose cycle comes from a
# pipe (no total known); nothing without a terminal or with -q, and the
# outputs are the same bytes.
C=$ROOT/cycles/vdi2198.csv
V=$ROOT/data/tmsn-alf-3500/vehicle.ini
# 636 variants: long enough (about 1 s) that the 0.2 s redraw shows at least once
run sweep "$C" "$V" --vary vehicle.mass_kg=4300:17000:20 -o plain.csv
exit_is 0
[ ! -s .err ] || fail "progress without a terminal: $(head -c 200 .err)"
if ! command -v script >/dev/null 2>&1; then echo "skip: no script(1)"; counted; return 0; fi
script -qec "\"$FCSIM\" sweep \"$C\" \"$V\" --vary vehicle.mass_kg=4300:17000:20 -o tty.csv" /dev/null >tty.txt 2>&1 </dev/null || :
same_bytes tty.csv "$W/plain.csv"
tr '\r' '\n' <tty.txt | grep -q '^ *[0-9]* % ([0-9]*/636 variants), [0-9.e+]* variants/s, [0-9]* s left' ||
    fail "no sweep progress line on a terminal: $(head -c 200 tty.txt | od -c | head -3)"
counted
script -qec "\"$FCSIM\" sweep \"$C\" \"$V\" --vary vehicle.mass_kg=4300:17000:20 -q -o q.csv" /dev/null >q.txt 2>&1 </dev/null || :
! grep -q 'variants/s' q.txt || fail "-q showed progress"
counted
# a run reading a slow pipe: rows for 0..2 s, a pause, rows to 4 s
cat >slow.sh <<'EOS'
printf 'time_s,speed_kmh\n0,0\n1,3.6\n2,3.6\n'
sleep 0.6
printf '3,3.6\n4,0\n'
EOS
script -qec "sh slow.sh | \"$FCSIM\" - \"$FIX/simple.ini\"" /dev/null >run.txt 2>&1 </dev/null || :
tr '\r' '\n' <run.txt | grep -q '^[0-9]* s, [0-9.e+]* s/s' || fail "no run progress on a terminal: $(head -c 200 run.txt | od -c | head -3)"
counted
# uncertainty: samples against the shard's total; the band is the same
# bytes with and without a terminal, and -q shows nothing (800 samples:
# about 0.6 s on one thread, so that the 0.2 s redraw shows)
printf 'vehicle.mass_kg = 4000 5000\nfuel.density_kg_per_l = 0.82 0.85\n' >r.ini
U="uncertainty \"$C\" \"$V\" --ranges r.ini --samples 800 -j 1"
run uncertainty "$C" "$V" --ranges r.ini --samples 800 -j 1
exit_is 0
[ ! -s .err ] || fail "uncertainty progress without a terminal: $(head -c 200 .err)"
cp .out u-plain.txt
script -qec "\"$FCSIM\" $U >u-tty.txt" /dev/null >u.txt 2>&1 </dev/null || :
same_bytes u-tty.txt "$W/u-plain.txt"
tr '\r' '\n' <u.txt | grep -q '^ *[0-9]* % ([0-9]*/800 samples), [0-9.e+]* samples/s, [0-9]* s left' ||
    fail "no uncertainty progress line on a terminal: $(head -c 200 u.txt | od -c | head -3)"
counted
script -qec "\"$FCSIM\" $U -q >u-q.txt" /dev/null >uq.txt 2>&1 </dev/null || :
same_bytes u-q.txt "$W/u-plain.txt"
! grep -q 'samples/s' uq.txt || fail "uncertainty -q showed progress"
counted
# calibrate: runs against the most it can make (2 ends + 200 iterations),
# here on a jump (exit 1, 43 iterations) over a 100000 s constant-speed
# cycle, so that it lasts long enough to draw
awk 'BEGIN { print "time_s,speed_kmh"; for (i = 0; i <= 100000; i++) print i ",18.849555921538759"
             for (t = 100001; t <= 100005; t++) print t ",28.274333882308138" }' >long.csv
K="calibrate long.csv \"$FIX/simple.ini\" --set engine.inertia_kgm2=1 --target-lph 5.35 --param auxiliaries.other_kw --range 27:30 -f json"
run calibrate long.csv "$FIX/simple.ini" --set engine.inertia_kgm2=1 --target-lph 5.35 --param auxiliaries.other_kw --range 27:30 -f json
exit_is 1
cp .out k-plain.txt
script -qec "\"$FCSIM\" $K >k-tty.txt" /dev/null >k.txt 2>&1 </dev/null || :
same_bytes k-tty.txt "$W/k-plain.txt"
tr '\r' '\n' <k.txt | grep -q '^ *[0-9]* % ([0-9]*/202 runs), [0-9.e+]* runs/s, [0-9]* s left' ||
    fail "no calibrate progress line on a terminal: $(head -c 200 k.txt | od -c | head -3)"
counted
script -qec "\"$FCSIM\" $K -q >k-q.txt" /dev/null >kq.txt 2>&1 </dev/null || :
! grep -q 'runs/s' kq.txt || fail "calibrate -q showed progress"
counted
# SIGTERM during a long band erases the progress line before fcsim dies of
# the signal (exit 143): the terminal's last bytes are the erase sequence
# (SIGINT is handled alike, but a background job of sh ignores it)
U="uncertainty \"$C\" \"$V\" --ranges \"$ROOT/data/tmsn-alf-3500/ranges.ini\" --samples 50000 -j 2"
script -qec "\"$FCSIM\" $U >/dev/null & p=\$!; sleep 1.5; kill -TERM \$p; wait \$p; echo rc=\$?" /dev/null >int.txt 2>&1 </dev/null || :
counted
grep -q 'rc=143' int.txt || fail "SIGTERM: $(tail -c 80 int.txt | od -c | tail -3)"
counted
tr '\r' '\n' <int.txt | grep -q 'samples/s' || fail "no band progress line before SIGTERM"
counted
# (dash may or may not report the job as "Terminated" first, by timing)
tr -d '\n' <int.txt | sed 's/Terminated\r//g' | grep -aqF "$(printf '\r\033[Krc=143')" ||
    fail "the progress line was not erased: $(tail -c 40 int.txt | od -An -c | tr -s " \n" " ")"
