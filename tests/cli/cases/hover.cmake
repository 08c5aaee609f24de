# `eglider hover`: keys, sweeps, the HDF5 output, and bad input (exit 2, no file left behind).
set(HOVER_DEFAULT campaigns/default.toml)

eglider_cli_case(hover_table CODE 0 ARGS hover ${HOVER_DEFAULT} --points 25
                 STDOUT "field +SYNTHETIC.*stable +1-D.*Q/M \\[C/kg\\].*3-D class")
eglider_cli_case(hover_json_keys CODE 0 ARGS hover ${HOVER_DEFAULT} --points 25 --json
                 STDOUT "\"synthetic\": true.*\"units\": {.*\"qm\": \"C kg-1\".*\"held_fixed\": {}.*\"rows\": \\[\n +{\n +\"x\": [-0-9.e]+,\n +\"qm\": [-0-9.e]+,\n +\"E_x\": [-0-9.e]+,\n +\"qm_E_x_needed\": [-0-9.e]+,\n +\"d2U_dx2\": [-0-9.e]+,\n +\"stable_1d\": (true|false),\n +\"class\": \"[a-z_]+\",\n +\"mode_type\": \"[a-z x]+\",\n +\"hessian_eigenvalues\": \\[")
# The hover charge's potential at x = -42 m, in volts: |V| of 1e5 to 1e7 V (6 or 7 digits before
# the point), the order the study's Q/M -5.05e-6 C/kg on a 1.33 kg, 0.065 m sphere implies
# (-0.93 MV; tests/analysis/hover_potential_test.cpp checks the closed form).
eglider_cli_case(hover_json_potential CODE 0 ARGS hover ${HOVER_DEFAULT} --from -42 --to -41 --points 2 --json
                 STDOUT "\"spacecraft_potential_V\": \"V\".*\"rows\": \\[\n +{\n +\"x\": -42\\.0,.*\"spacecraft_potential_V\": -?[1-9][0-9][0-9][0-9][0-9][0-9][0-9]?\\.[0-9]+\n")
eglider_cli_case(hover_table_potential CODE 0 ARGS hover ${HOVER_DEFAULT} --points 25
                 STDOUT "Q/M \\[C/kg\\] +V_sc \\[V\\] +E_x \\[V/m\\]")
# The campaign's own radius normalises to exactly 1.
eglider_cli_case(hover_sweep_radius CODE 0
                 ARGS hover ${HOVER_DEFAULT} --points 13 --sweep radius=0.065,0.5 --json
                 STDOUT "\"held_fixed\": {\n +\"radius\": \"spacecraft mass.*\"radius\": 0\\.065,\n +\"qm_normalized\": 1\\.0\n.*\"radius\": 0\\.5,\n +\"qm_normalized\": [0-9]")
eglider_cli_case(hover_sweep_distance CODE 0
                 ARGS hover ${HOVER_DEFAULT} --points 13 --sweep distance_au=0.4,3.3 --json
                 STDOUT "\"distance_au\": \"the plasma field.*\"distance_au\": 3\\.3,\n +\"qm_normalized\": [0-9]")
eglider_cli_case(hover_sweep_tables CODE 0
                 ARGS hover ${HOVER_DEFAULT} --points 13 --sweep distance_au=0.4
                 STDOUT "sweep +distance_au.*held fixed: the plasma field.*distance_au = 0\\.4 AU")
# No field: no charge hovers anywhere, and the JSON says null rather than printing inf or NaN.
eglider_cli_case(hover_no_field_null CODE 0 ARGS hover ${EGLIDER_CLI_DATA}/minimal.toml --points 5 --json
                 STDOUT "\"qm\": null,.*\"note\": \"E_x = 0")
eglider_cli_case(hover_out_file CODE 0
                 ARGS hover ${HOVER_DEFAULT} --points 13 --sweep radius=0.1,1 --sweep distance_au=2.2
                      --out ${EGLIDER_CLI_OUT}/hover.h5
                 FILE ${EGLIDER_CLI_OUT}/hover.h5)

eglider_cli_case(hover_points_too_few CODE 2
                 ARGS hover ${HOVER_DEFAULT} --points 1 --out ${EGLIDER_CLI_OUT}/hover_bad.h5
                 STDERR "--points" NO_FILE ${EGLIDER_CLI_OUT}/hover_bad.h5)
eglider_cli_case(hover_from_above_to CODE 2
                 ARGS hover ${HOVER_DEFAULT} --from 20 --to -20 --out ${EGLIDER_CLI_OUT}/hover_bad.h5
                 STDERR "--from 20 --to -20: --from must be below --to" NO_FILE ${EGLIDER_CLI_OUT}/hover_bad.h5)
eglider_cli_case(hover_inside_body CODE 2 ARGS hover ${HOVER_DEFAULT} --from -10 --to 10
                 STDERR "every point lies inside the body")
eglider_cli_case(hover_from_not_a_number CODE 2 ARGS hover ${HOVER_DEFAULT} --from abc
                 STDERR "--from")
eglider_cli_case(hover_unknown_sweep CODE 2
                 ARGS hover ${HOVER_DEFAULT} --sweep radiu=0.1 --out ${EGLIDER_CLI_OUT}/hover_bad.h5
                 STDERR "unknown sweep 'radiu'; did you mean 'radius'" NO_FILE ${EGLIDER_CLI_OUT}/hover_bad.h5)
eglider_cli_case(hover_negative_radius CODE 2 ARGS hover ${HOVER_DEFAULT} --sweep radius=0.1,-1
                 STDERR "--sweep radius: every value must be > 0 \\(got -1\\)")
eglider_cli_case(hover_zero_distance CODE 2 ARGS hover ${HOVER_DEFAULT} --sweep distance_au=0
                 STDERR "--sweep distance_au: every value must be > 0")
eglider_cli_case(hover_sweep_not_a_number CODE 2 ARGS hover ${HOVER_DEFAULT} --sweep radius=0.1,x
                 STDERR "--sweep radius: 'x' is not a finite number")
eglider_cli_case(hover_sweep_no_values CODE 2 ARGS hover ${HOVER_DEFAULT} --sweep radius
                 STDERR "--sweep radius: expected radius=V1,V2")
eglider_cli_case(hover_sweep_twice CODE 2
                 ARGS hover ${HOVER_DEFAULT} --sweep radius=0.1 --sweep radius=0.2
                 STDERR "--sweep radius: given twice")

# The study's Sec. IV.B: hovering over the sunlit face needs Q/M "of the order of 1e-5 C/kg".
# The study reads it off Fig. 11, so half a decade either way, [3.2e-6, 3.2e-5] in magnitude,
# at x = -42 m, where it finds stable sunlit hovering (docs/validation.md).
eglider_cli_case(hover_study_order_of_magnitude CODE 0
                 ARGS hover ${HOVER_DEFAULT} --from -42 --to -41 --points 2 --json
                 STDOUT "\"x\": -42\\.0,\n +\"qm\": -(3\\.[2-9][0-9]*e-06|[4-9](\\.[0-9]+)?e-06|[12](\\.[0-9]+)?e-05|3(\\.[01][0-9]*)?e-05),")
