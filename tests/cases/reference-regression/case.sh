# CI regression on the reference truck (docs/validation.md):
#  - full scope against the measured 4.3 L/h (+-5 %), and pinned to its
#    own current prediction (+-1 %) so that any model drift shows;
#  - article scope against the article's model: 3.24 km (+-1 %) and
#    3.937 L in 3600 s (+-3 %);
#  - both feasible in every interval (--strict).
V="$ROOT/data/tmsn-alf-3500"
C="$ROOT/cycles/vdi2198.csv"
run "$C" "$V/vehicle.ini" --expect-lph 4.3:5 --strict
exit_is 0
run "$C" "$V/vehicle.ini" --expect-lph 4.2929:1 --format json
exit_is 0
json_is distance_km 3.24 0.01
json_is infeasible_steps 0 0
run "$C" "$V/article-scope.ini" --expect-lph 3.937:3 --strict --format json
exit_is 0
json_is distance_km 3.24 0.01
json_is fuel_l 3.93699 0.03
json_is fuel_g 3291.32 0.03
