run -h
exit_is 0
for o in --steps --set --format --no-header --expect-lph --strict --help --version; do
    stdout_has "$o"
done
for k in mass_kg rolling_coeff wheel_radius_m frontal_area_m2 drag_coeff \
         rotating_mass_factor towing_force_n gear_ratio_forward table \
         full_load fuel_map idle_rpm lift_rpm steer_kw fan_kw_at_rated \
         density_kg_per_l lhv_mj_per_kg; do
    stdout_has "$k"
done
run -V
exit_is 0
stdout_has "fcsim 1.0.0"
