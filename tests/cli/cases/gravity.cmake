# Spherical-harmonics gravity: the shipped harmonics campaign validates and runs; every kind of bad
# coefficient file or key is refused with exit 2 and one line naming the file, the line and what
# is valid. The bad files are written here, at configure time, each beside a campaign naming it.
set(gravity_dir ${EGLIDER_CLI_OUT}/gravity)
file(MAKE_DIRECTORY ${gravity_dir})

# A campaign using coefficient file NAME (written with CONTENT) and extra [body] lines BODY.
function(gravity_campaign name content body)
  file(WRITE ${gravity_dir}/${name} "${content}")
  file(WRITE ${gravity_dir}/${name}.toml
       "[body]\nradius = 14.0\ngravity = \"spherical_harmonics\"\ngravity_file = \"${name}\"\n${body}\n"
       "[spacecraft]\nmass = 1.33\nradius = 0.065\nsrp = \"none\"\n"
       "[initial]\nposition = [-30.0, 0.0, 0.0]\n[propagation]\nduration = 600.0\n")
endfunction()

set(header "reference_radius_m 14.0\ngm_m3_s2 0.0017\nmax_degree 2\n")
set(icgem_head "free text before the header\nbegin_of_head\nproduct_type gravity_field\nearth_gravity_constant 0.0017\nradius 14.0\nmax_degree 2\nerrors no\n")

eglider_cli_case(gravity_shipped_validates CODE 0 ARGS validate campaigns/reference-harmonics.toml)
eglider_cli_case(gravity_shipped_runs CODE 0
                 ARGS run campaigns/reference-harmonics.toml --samples 4 --backend cpu --no-report
                      --out ${EGLIDER_CLI_OUT}/gravity_run.h5
                 FILE ${EGLIDER_CLI_OUT}/gravity_run.h5)

gravity_campaign(good.txt "${header}2 0 -0.05 0\n" "")
eglider_cli_case(gravity_good_file CODE 0 ARGS validate ${gravity_dir}/good.txt.toml)
gravity_campaign(good.gfc "${icgem_head}norm fully_normalized\ntide_system zero_tide\nend_of_head\ngfc 2 0 -0.05 0 1e-9 0\ngfc 2 2 0.02 -0.01\n" "")
eglider_cli_case(gravity_good_icgem CODE 0 ARGS validate ${gravity_dir}/good.gfc.toml)

gravity_campaign(degree.txt "reference_radius_m 14.0\ngm_m3_s2 0.0017\nmax_degree 500\n" "")
eglider_cli_case(gravity_degree_too_high CODE 2 ARGS validate ${gravity_dir}/degree.txt.toml
                 STDERR "degree.txt:3: max_degree: expected a whole number from 0 to 200 \\(got '500'\\)")
gravity_campaign(number.txt "${header}2 0 abc 0\n" "")
eglider_cli_case(gravity_bad_number CODE 2 ARGS validate ${gravity_dir}/number.txt.toml
                 STDERR "number.txt:4: C: expected a finite number \\(got 'abc'\\)")
gravity_campaign(order.txt "${header}1 2 0.1 0\n" "")
eglider_cli_case(gravity_order_above_degree CODE 2 ARGS validate ${gravity_dir}/order.txt.toml
                 STDERR "order.txt:4: order m = 2 above degree n = 1: valid orders are 0 <= m <= n")
gravity_campaign(beyond.txt "${header}3 0 0.1 0\n" "")
eglider_cli_case(gravity_degree_beyond_max CODE 2 ARGS validate ${gravity_dir}/beyond.txt.toml
                 STDERR "beyond.txt:4: degree n: expected a whole number from 0 to 2 \\(got '3'\\)")
gravity_campaign(twice.txt "${header}2 0 -0.05 0\n# again\n2 0 -0.04 0\n" "")
eglider_cli_case(gravity_duplicate CODE 2 ARGS validate ${gravity_dir}/twice.txt.toml
                 STDERR "twice.txt:6: C and S of degree 2 order 0 were already given on line 4")
gravity_campaign(s_n0.txt "${header}2 0 -0.05 0.1\n" "")
eglider_cli_case(gravity_sine_of_order_0 CODE 2 ARGS validate ${gravity_dir}/s_n0.txt.toml
                 STDERR "s_n0.txt:4: S of degree 2 order 0 must be 0")
gravity_campaign(c00.txt "${header}0 0 0.9 0\n" "")
eglider_cli_case(gravity_c00 CODE 2 ARGS validate ${gravity_dir}/c00.txt.toml
                 STDERR "c00.txt:4: C_00 must be 1")
gravity_campaign(fields.txt "${header}2 0 -0.05\n" "")
eglider_cli_case(gravity_short_line CODE 2 ARGS validate ${gravity_dir}/fields.txt.toml
                 STDERR "fields.txt:4: expected 'n m C S' \\(4 fields, got 3\\)")
gravity_campaign(key.txt "reference_radius 14.0\n" "")
eglider_cli_case(gravity_unknown_header_key CODE 2 ARGS validate ${gravity_dir}/key.txt.toml
                 STDERR "key.txt:1: unknown header key 'reference_radius': valid keys are reference_radius_m, gm_m3_s2, max_degree")
gravity_campaign(nogm.txt "reference_radius_m 14.0\nmax_degree 2\n2 0 -0.05 0\n" "")
eglider_cli_case(gravity_missing_header_key CODE 2 ARGS validate ${gravity_dir}/nogm.txt.toml
                 STDERR "nogm.txt:3: the header lacks gm_m3_s2")
gravity_campaign(unnormalized.gfc "${icgem_head}norm unnormalized\nend_of_head\n" "")
eglider_cli_case(gravity_icgem_unnormalised CODE 2 ARGS validate ${gravity_dir}/unnormalized.gfc.toml
                 STDERR "unnormalized.gfc:8: norm 'unnormalized' is not supported: eglider reads fully_normalized coefficients only")
gravity_campaign(gfct.gfc "${icgem_head}end_of_head\ngfct 2 0 -0.05 0 0 0 20000101\n" "")
eglider_cli_case(gravity_icgem_time_variable CODE 2 ARGS validate ${gravity_dir}/gfct.gfc.toml
                 STDERR "gfct.gfc:9: keyword 'gfct' is not supported \\(time-variable ICGEM 2.0 terms\\): valid coefficient lines are 'gfc n m C S \\[sigma_C sigma_S\\]'")
gravity_campaign(nohead.gfc "${icgem_head}gfc 2 0 -0.05 0\n" "")
eglider_cli_case(gravity_icgem_no_end_of_head CODE 2 ARGS validate ${gravity_dir}/nohead.gfc.toml
                 STDERR "nohead.gfc:8: coefficient line inside the header: end_of_head is missing")

eglider_cli_case(gravity_missing_file CODE 2 ARGS validate ${EGLIDER_CLI_DATA}/gravity_missing_file.toml
                 STDERR "cannot open gravity coefficient file '.*no-such-coefficients.txt'")
eglider_cli_case(gravity_file_without_harmonics CODE 2
                 ARGS validate ${EGLIDER_CLI_DATA}/gravity_file_with_point.toml
                 STDERR "gravity_file_with_point.toml:5: body.gravity_file: only valid with body.gravity = \"spherical_harmonics\"")
gravity_campaign(mu.txt "${header}" "mu = 0.002")
eglider_cli_case(gravity_mu_conflict CODE 2 ARGS validate ${gravity_dir}/mu.txt.toml
                 STDERR "mu.txt.toml:5: body.mu: differs from the GM of .*mu.txt \\(0.0017 m\\^3/s\\^2\\)")
