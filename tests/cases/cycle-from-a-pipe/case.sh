# A cycle read from a pipe is used row by row as it arrives (regression:
# rows were read 64 at a time, or 256 on a reader thread, so an error in
# the third row waited until the writer closed the pipe).  The writer
# sends three rows, the third lifting with a vehicle that cannot, then
# keeps the pipe open until fcsim has answered (10 s at most): fcsim must
# answer before the pipe closes.
mkfifo "$W/cycle.fifo"
(
    printf 'time_s,speed_kmh,lift_mps\n0,0,0\n1,0,0\n2,0,0.3\n'
    i=0
    while [ ! -e "$W/answered" ] && [ $i -lt 100 ]; do
        sleep 0.1
        i=$((i + 1))
    done
    if [ -e "$W/answered" ]; then echo before >"$W/verdict"; else echo after >"$W/verdict"; fi
) >"$W/cycle.fifo" &
run cycle.fifo "$FIX/simple.ini"
touch "$W/answered"
wait
exit_is 3
stderr_has "cycle.fifo:4:5: lift_mps > 0 needs [hydraulics] lift_area_cm2"
[ "$(cat "$W/verdict")" = before ] || fail "fcsim answered only after the writer closed the pipe"
