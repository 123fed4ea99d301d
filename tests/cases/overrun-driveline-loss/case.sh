# Overrun (coasting in gear, the wheels driving the turbine) books the
# driveline loss of that reverse power flow, as a rolling reversal does
# (docs/model.md 9): the brakes are spared E_c = |E_t|/eta of which
# E_c - |E_t| is driveline heat.  On a cycle with no traction at all the
# run's driveline_loss is therefore sum |T_t w_t dt| (1/eta - 1) over the
# intervals with negative turbine torque, eta = 0.96 x 0.95 (the reference
# truck), to the per-step CSV's printed digits (1e-3); it used to be 0.
V=$ROOT/data/tmsn-alf-3500/vehicle.ini
run cycle.csv "$V" --format json -o steps.csv
exit_is 0
json_is wheel_traction 0 0
got=$(sed -n 's/^ *"driveline_loss": \([^,]*\),$/\1/p' .out)
want=$(awk -F, '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { t = $(c["turbine_torque_nm"]); n = $(c["turbine_rpm"]); if (t < 0) s += -t * n * 3.14159265358979 / 30 * 1 }
    END { printf "%.17g", s * (1 / (0.96 * 0.95) - 1) / 1000 }' steps.csv)
counted
awk -v w="$want" 'BEGIN { exit !(w > 1) }' || fail "the cycle has no overrun: $want kJ"
near "$got" "$want" 1e-3 || fail "driveline_loss $got kJ, want $want"
# drag.csv: the converter's overrun drag exceeds the braking the cycle
# asks for: the surplus is unmet traction and braking the cycle did not ask
# for, the intervals are flagged plugging, the friction brakes (brake +
# creep) stay >= 0 (they were -114 kJ; to rounding: they are the difference
# of two sums of some 100 kJ, so -1e-9 kJ is allowed), and the driveline
# heat is as above
run drag.csv "$V" --format json -o steps2.csv
exit_is 0
j() { sed -n "s/^ *\"$1\": \([^,]*\),\{0,1\}$/\1/p" .out | head -n 1; }
counted
awk -v p="$(j plugging_steps)" -v u="$(j unmet_traction)" -v f="$(j friction_brakes)" \
    'BEGIN { exit !(p > 0 && u > 0 && f >= -1e-9) }' ||
    fail "plugging $(j plugging_steps), unmet $(j unmet_traction), friction brakes $(j friction_brakes)"
want=$(awk -F, '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { t = $(c["turbine_torque_nm"]); n = $(c["turbine_rpm"]); if (t < 0) s += -t * n * 3.14159265358979 / 30 * 1 }
    END { printf "%.17g", s * (1 / (0.96 * 0.95) - 1) / 1000 }' steps2.csv)
near "$(j driveline_loss)" "$want" 1e-3 || fail "drag.csv: driveline_loss $(j driveline_loss) kJ, want $want"
