# docs/traces.md's workflow runs as written and gives the figures it
# quotes: its one ```sh block is run in $W (build/fcsim, data/ and
# examples/ linked to this build and the repository).
mkdir build
ln -s "$FCSIM" build/fcsim
ln -s "$ROOT/data" data
ln -s "$ROOT/examples" examples
awk '/^```sh$/ { on = 1; next } /^```$/ { on = 0 } on' "$ROOT/docs/traces.md" > workflow.sh
counted
[ -s workflow.sh ] || fail "docs/traces.md has no sh block"
sh -e workflow.sh 2> workflow.err || fail "the workflow failed: $(head -c 300 workflow.err)"
grep -qF "cannot determine fuel.density_kg_per_l" workflow.err || fail "no density warning"
grep -qF "best lag 4 samples (1.000 s)" compare-before.txt || fail "lag not found"
got() { awk -v k="$1" '$1 == k { print $3 }' fit.txt; }
# the figures docs/traces.md quotes, to its rounding
near "$(got converter.capacity_factor)" 1.1521 5e-5 || fail "capacity_factor $(got converter.capacity_factor)"
near "$(got auxiliaries.other_kw)" 2.996 2e-4 || fail "other_kw $(got auxiliaries.other_kw)"
near "$(got hydraulics.lift_efficiency)" 0.9496 5e-5 || fail "lift_efficiency $(got hydraulics.lift_efficiency)"
grep -q '^fuel.density_kg_per_l .*not identifiable' fit.txt || fail "density not flagged"
grep -qF "5 iterations, 50 runs, converged" fit.txt || fail "iterations: $(grep runs fit.txt)"
rpm_r2() { awk '/^engine_rpm/ { e = 1 } e && $1 == "all" { print $6; exit }' "$1"; }
near "$(rpm_r2 compare-before.txt)" 0.4266 1e-3 || fail "R2 before $(rpm_r2 compare-before.txt)"
near "$(rpm_r2 compare-after.txt)" 0.9997 1e-4 || fail "R2 after $(rpm_r2 compare-after.txt)"
# the fit warning the doc quotes: the truth's own infeasible intervals
grep -qF "fcsim: warning: the run at the fitted values has 36 infeasible intervals (24 overload, 12 lift-limited)" workflow.err || fail "no infeasible warning from the fit: $(grep infeasible workflow.err)"
# step 4: the compare plots, well-formed, one panel group per channel
for f in compare-before.svg compare-after.svg; do
    counted
    "$(dirname "$FCSIM")/xmlcheck" "$f" || fail "$f is not well-formed"
    near "$(grep -c '^<g class="channel"' "$f")" 3 0 || fail "$f: not 3 channel groups"
    grep -q 'lag 4 samples (1.000 s) applied' "$f" || fail "$f: the lag is not in the title"
done
