# eglider equilibria: keys of the JSON document, the HDF5 file, and every kind of bad input.

# The reference case at Q = 0: one unstable dark-side point at the root of
# 3 N^2 x - mu/x^2 + a_p = 0, x = 177.452548 m (tests/analysis/equilibria_test.cpp). It lies
# beyond the study grid's 112 m edge, so the region is the 300 m box (with Q/M = 0 the field
# does not bound the search).
set(EQ_BOX -300,300,-300,300,-300,300)
eglider_cli_case(equilibria_reference_json CODE 0
                 ARGS equilibria campaigns/reference.toml --qm 0 --region ${EQ_BOX} --json
                 STDOUT "\"campaign\": {.*\"field\": {.*\"synthetic\": true.*\"convention\": \"U\\(r\\) = .*C = \\|v\\|\\^2 \\+ 2U.*\"region\": \\[.*\"qm\": \\[.*\"units\": {.*\"equilibria\": \\[\n +{\n +\"position\": \\[\n +177\\.45254[0-9]*,\n +0\\.0,\n +0\\.0\n +\\],\n +\"qm\": 0\\.0,\n +\"spacecraft_potential_V\": 0\\.0,\n +\"altitude\": 163\\.45254[0-9]*,\n +\"U\": -[0-9.e-]+,\n +\"hessian_eigenvalues\": \\[.*\"linear_eigenvalues\": \\[\n +\\[\n +[0-9.e-]+,\n +[0-9.e-]+\n +\\],.*\"class\": \"unstable\",\n +\"mode_type\": \"saddle x center x center\",\n +\"stable_1d\": false,\n +\"collinear\": true,\n +\"residual\": [0-9.e-]+\n")
# The study's Fig. 10: with Q = -10 uC (Q/M = -7.519e-6 C/kg on 1.33 kg) a collinear sunlit
# equilibrium exists above the photoelectron layer (tens of metres out; docs/validation.md).
eglider_cli_case(equilibria_default_sunlit_collinear CODE 0
                 ARGS equilibria campaigns/default.toml --qm -7.519e-6 --json
                 STDOUT "\"synthetic\": true.*\"position\": \\[\n +-[1-5][0-9]\\.[0-9]+,\n +0\\.0,\n +0\\.0\n +\\],\n +\"qm\": -7\\.519e-06,\n +\"spacecraft_potential_V\": -[0-9.e+]+,\n +\"altitude\": [1-4][0-9]\\.[0-9]+,")
eglider_cli_case(equilibria_table CODE 0
                 ARGS equilibria campaigns/reference.toml --qm-list 0,1e-6 --region ${EQ_BOX}
                 STDOUT "Q/M = 0 C/kg \\(spacecraft potential 0 V\\): 1 equilibrium.*177\\.45254[0-9] +0\\.000000 +0\\.000000.*unstable +saddle x center x center +no.*Q/M = 1e-06 C/kg")
eglider_cli_case(equilibria_out CODE 0
                 ARGS equilibria campaigns/reference.toml --qm 0
                      --out ${EGLIDER_CLI_OUT}/equilibria.h5
                 STDOUT "wrote .*equilibria.h5" FILE ${EGLIDER_CLI_OUT}/equilibria.h5)
eglider_cli_case(equilibria_missing_qm CODE 2 ARGS equilibria campaigns/reference.toml
                 STDERR "exactly one of --qm QM or --qm-list")
eglider_cli_case(equilibria_both_qm CODE 2
                 ARGS equilibria campaigns/reference.toml --qm 0 --qm-list 0,1e-6
                 STDERR "exactly one of --qm QM or --qm-list")
eglider_cli_case(equilibria_qm_not_finite CODE 2 ARGS equilibria campaigns/reference.toml --qm nan
                 STDERR "--qm: must be a finite number in C/kg \\(got 'nan'\\)")
eglider_cli_case(equilibria_qm_list_bad CODE 2
                 ARGS equilibria campaigns/reference.toml --qm-list 0,,1e-6
                 STDERR "--qm-list: must be comma-separated finite numbers")
eglider_cli_case(equilibria_region_count CODE 2
                 ARGS equilibria campaigns/reference.toml --qm 0 --region -1,1,-1,1,-1
                      --out ${EGLIDER_CLI_OUT}/bad_region.h5
                 STDERR "--region: expected 6 finite numbers X0,X1,Y0,Y1,Z0,Z1"
                 NO_FILE ${EGLIDER_CLI_OUT}/bad_region.h5)
eglider_cli_case(equilibria_region_order CODE 2
                 ARGS equilibria campaigns/reference.toml --qm 0 --region -1,1,2,2,-1,1
                 STDERR "--region: needs y0 < y1 \\(got y0 = 2, y1 = 2\\)")
eglider_cli_case(equilibria_eccentric CODE 2
                 ARGS equilibria ${EGLIDER_CLI_DATA}/equilibria_eccentric.toml --qm 0
                      --out ${EGLIDER_CLI_OUT}/eccentric.h5
                 STDERR "orbit.eccentricity = 0.2: the equilibrium analyses need a circular orbit"
                 NO_FILE ${EGLIDER_CLI_OUT}/eccentric.h5)
eglider_cli_case(equilibria_unwritable_out CODE 2
                 ARGS equilibria campaigns/reference.toml --qm 0 --out /nonexistent-dir/e.h5
                 STDERR "/nonexistent-dir/e.h5")
# A region wider than the default (the study grid, 168 x 84 x 84 m) gets proportionally more
# seeds (2x wider: 48 per axis, no warning); past 64 per axis the lattice thins out and the
# command says so.
eglider_cli_case(equilibria_wide_region_scaled CODE 0
                 ARGS equilibria campaigns/reference.toml --qm 0 --region -140,196,-84,84,-84,84
                 STDOUT "177\\.45254[0-9] +0\\.000000 +0\\.000000")
eglider_cli_case(equilibria_very_wide_region_warns CODE 0
                 ARGS equilibria campaigns/reference.toml --qm 0
                      --region -60000,60000,-600,600,-600,600
                 STDERR "warning: --region: 64 seeds per axis lie 1875 m apart, coarser than the default region's 7 m")

# The interpolation scheme: the analyses' default is tricubic-phi and every output names it;
# --interpolation overrides it, and is refused where there is no grid to interpolate.
# (campaigns/default.toml names trilinear-e; reference.toml names none.)
eglider_cli_case(equilibria_interpolation_default CODE 0
                 ARGS equilibria campaigns/reference.toml --qm 0 --json
                 STDOUT "\"field\": {.*\"interpolation\": \"tricubic-phi\".*\"convention\"")
eglider_cli_case(equilibria_interpolation_named CODE 0
                 ARGS equilibria campaigns/default.toml --qm -7.519e-6 --json
                 STDOUT "\"field\": {.*\"interpolation\": \"trilinear-e\".*\"convention\"")
eglider_cli_case(equilibria_interpolation_table CODE 0
                 ARGS equilibria campaigns/default.toml --qm -7.519e-6 --interpolation tricubic-phi
                 STDOUT "field +SYNTHETIC .*interpolation tricubic-phi")
eglider_cli_case(equilibria_interpolation_unknown CODE 2
                 ARGS equilibria campaigns/default.toml --qm 0 --interpolation tricubic
                 STDERR "--interpolation: tricubic not in {trilinear-e,tricubic-phi}")
eglider_cli_case(equilibria_interpolation_no_grid CODE 2
                 ARGS equilibria campaigns/uniform-field-hover.toml --qm 0 --interpolation tricubic-phi
                 STDERR "--interpolation: only valid with a gridded field")
