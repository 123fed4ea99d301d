# --plot on a run and `fcsim plot` on its steps: well-formed SVG (checked
# by build/xmlcheck), the same bytes for the same input, stdout by default
XMLCHECK=$(dirname "$FCSIM")/xmlcheck
run "$FIX/mixed.csv" "$FIX/simple.ini" --set hydraulics.lift_area_cm2=24.63 --set hydraulics.pump_displacement_cc=31.5 -o steps.csv --plot a.svg
exit_is 0
stdout_has "Mean fuel consumption"
"$XMLCHECK" a.svg || fail "a.svg is not well-formed"
grep -q 'id="engine-map"' a.svg || fail "--plot without the engine map"
grep -q 'id="energy-audit"' a.svg || fail "--plot without the energy audit"
grep -q "from the run's energy audit" a.svg || fail "--plot does not use the run's audit"
run "$FIX/mixed.csv" "$FIX/simple.ini" --set hydraulics.lift_area_cm2=24.63 --set hydraulics.pump_displacement_cc=31.5 --plot b.svg
exit_is 0
same_bytes a.svg "$W/b.svg"
# from the per-step CSV
run plot steps.csv -o c.svg
exit_is 0
stdout_empty
"$XMLCHECK" c.svg || fail "c.svg is not well-formed"
grep -q 'id="engine-map"' c.svg && fail "an engine map without --vehicle"
grep -q "integrated from the steps" c.svg || fail "no audit from the steps"
run plot steps.csv -o d.svg
same_bytes c.svg "$W/d.svg"
run plot steps.csv
exit_is 0
same_bytes .out "$W/c.svg"
run plot steps.csv --vehicle "$FIX/simple.ini" --from 2 --to 8 -o e.svg
exit_is 0
"$XMLCHECK" e.svg || fail "e.svg is not well-formed"
grep -q 'id="engine-map"' e.svg || fail "--vehicle without the engine map"
grep -q '2.0–8.0 s: ' e.svg || fail "the window is not in the title"
ls -a | grep -q '^\.fcsim-' && fail "temporary file left"
run plot --help
exit_is 0
stdout_has "Usage: fcsim plot STEPS.csv"
