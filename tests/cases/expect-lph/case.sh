# 2.6316 L/h: within 5 % of 2.6, not within 1 % of 2.5
run "$FIX/const1000.csv" "$FIX/simple.ini" --expect-lph 2.6
exit_is 0
stderr_has "from the expected 2.6 L/h (tolerance 5 %)"
stderr_has ": ok"
run "$FIX/const1000.csv" "$FIX/simple.ini" --expect-lph 2.5:1
exit_is 1
stderr_has "+5.26 %"
stderr_has "FAILED"
run "$FIX/const1000.csv" "$FIX/simple.ini" --expect-lph 2.5:5.3
exit_is 0
