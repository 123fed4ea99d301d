# A run's summary is the same bytes whether it writes the per-step CSV or
# not: without a step callback the library books a repeated standing
# interval's audit only (docs/performance.md, fourth kernel round), with
# one it computes every step.  Three trucks, on a cycle that stands
# (idling, lifting, gear changes at rest, two time steps) between
# driving forward and reversing from rest, and on 5 minutes of the
# VDI 2198 cycle with rolling reversals; text, JSON and CSV summaries.
cat >stand.csv <<'EOF'
time_s,speed_kmh,lift_mps,steer,gear
0,0,0,0,F
1,0,0,0,F
2,0,0,0,F
3,0,0,0,R
4,0,0,0,R
5,3,0,0,R
6,0,0,0,R
7,0,0,0,R
8,0,0,0,F
8.5,0,0,0,F
9,0,0,0,F
10,0,0,0,N
11,0,0,0,N
12,0,0.3,0,N
13,0,0.3,0,N
14,0,0.3,0.5,N
15,0,0.3,0.5,N
16,6,0,0,F
17,6,0,0,F
18,0,0,0,F
19,0,0,0,F
20,3,0,0,R
21,6,0,0,R
22,6,0,0,R
23,6,0,0,R
24,6,0,0,R
25,6,0,0,R
26,6,0,0,R
27,6,0,0,R
28,6,0,0,R
29,6,0,0,R
30,0,0,0,R
31,0,0,0,R
EOF
run cycle vdi2198 --duration-s 300 --rolling-reversal 0.5 -o vdi.csv
exit_is 0
for v in "$ROOT/data/tmsn-alf-3500/vehicle.ini" "$ROOT/data/generic-2500/vehicle.ini" \
         "$ROOT/tests/fixtures/vecto/vehicle.ini"; do
    for c in stand.csv vdi.csv; do
        for f in text json csv; do
            run "$c" "$v" --format "$f"
            exit_is 0
            cp .out quick.out
            run "$c" "$v" --format "$f" -o steps.csv
            exit_is 0
            counted
            cmp -s .out quick.out ||
                fail "$c on $v, --format $f: the summary differs with -o: $(diff quick.out .out | head -5)"
        done
    done
done
