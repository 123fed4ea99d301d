#!/bin/sh
# examples/design-study.sh -- design levers of the reference truck, one at
# a time and combined, as batch tables (docs/batch.md).
#
#   sh examples/design-study.sh [FCSIM] [OUTDIR]
#
# Writes OUTDIR/{axle,wheel,mass,converter,engine}.csv (each lever alone),
# OUTDIR/factorial.csv (a 3 x 3 x 2 factorial, 2 threads) and
# OUTDIR/sensitivity.txt.  Every row can be
# reproduced by one `fcsim CYCLE VEHICLE --set ...` run.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
fcsim=${1:-$root/build/fcsim}
out=${2:-.}
cyc=$root/cycles/vdi2198.csv
veh=$root/data/tmsn-alf-3500/vehicle.ini
mkdir -p "$out"

# An alternative engine map: the same Heywood-shaped surface with the
# part-load level held to the public range (idle 0.9 L/h).
awk -v k=1.742 -f "$root/data/tmsn-alf-3500/fuel_map.awk" \
    "$root/data/sources/fuel_map_synth_tumosan3dn_from_ci37.csv" >"$out/map-public-range.csv"

# Each lever on its own: axle (differential) ratio, wheel radius, curb
# weight (through the test mass), converter capacity, engine map.
"$fcsim" sweep "$cyc" "$veh" --vary driveline.differential_ratio=2.5,2.818,3.2 -o "$out/axle.csv"
"$fcsim" sweep "$cyc" "$veh" --vary vehicle.wheel_radius_m=0.29,0.318,0.346 -o "$out/wheel.csv"
"$fcsim" sweep "$cyc" "$veh" --vary vehicle.mass_kg=8010:9010:500 -o "$out/mass.csv"
"$fcsim" sweep "$cyc" "$veh" --vary converter.capacity_factor=0.8,1,1.25 -o "$out/converter.csv"
"$fcsim" sweep "$cyc" "$veh" -o "$out/engine.csv" \
    --vary engine.fuel_map="$root/data/tmsn-alf-3500/fuel_map.csv,$out/map-public-range.csv"

# Combined: converter capacity x axle ratio x wheel radius.
"$fcsim" sweep "$cyc" "$veh" --vary converter.capacity_factor=0.8,1,1.25 \
    --vary driveline.differential_ratio=2.5,2.818,3.2 \
    --vary vehicle.wheel_radius_m=0.318,0.346 --jobs 2 -o "$out/factorial.csv"

"$fcsim" sensitivity "$cyc" "$veh" --jobs 2 >"$out/sensitivity.txt"
echo "wrote $out/{axle,wheel,mass,converter,engine,factorial}.csv and $out/sensitivity.txt"
