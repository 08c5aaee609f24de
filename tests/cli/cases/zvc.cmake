# `eglider zvc`: JSON keys, the summary, the HDF5 output, and bad input (exit 2, no file left).
set(ZVC_DEFAULT campaigns/default.toml)
set(ZVC_QM -7.519e-6)  # the study's Fig. 9 case Q = -10 uC on its 1.33 kg spacecraft (C/kg)
set(ZVC_BAD ${EGLIDER_CLI_OUT}/zvc_bad.h5)

eglider_cli_case(zvc_json_keys CODE 0
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --resolution 64,48 --backend cpu --json
                 STDOUT "\"plane\": \"xy\",\n +\"axes\": \\[\n +\"x\",\n +\"y\"\n +\\],\n +\"normal_axis\": \"z\",\n +\"offset_m\": 0\\.0,\n +\"extent_m\": \\[\n +-56\\.0,.*\"resolution\": \\[\n +64,\n +48\n +\\],\n +\"charge_to_mass_C_kg\": -7\\.519e-06,\n +\"backend\": \"cpu\",\n +\"device\": \"CPU.*\"U_min_m2_s2\": -[0-9].*\"U_max_m2_s2\": -?[0-9].*\"runtime_s\": [0-9].*\"equilibria\": \\[\n +{\n +\"position_m\": \\[.*\"class\": \"(stable|gyroscopically_stable|unstable)\",\n +\"mode_type\": \"[a-z x]+\",.*\"jacobi_C_m2_s2\": -?[0-9].*\"field\": {.*\"synthetic\": true.*\"convention\": \"U\\(r\\) = -mu/r - N\\^2/2 \\(3x\\^2 - z\\^2\\) \\+ \\(Q/M\\) phi_e\\(r\\) - a_p \\. r \\(study eq\\. 37\\), RIC frame; Jacobi integral C = \\|v\\|\\^2 \\+ 2U, motion confined to 2U\\(r\\) <= C\",\n +\"units\": {\n +\"U\": \"m2 s-2\"")
# --charge is in coulomb: -1.33e-4 C on the 1.33 kg spacecraft is Q/M = -1e-4 C/kg.
eglider_cli_case(zvc_charge_over_mass CODE 0
                 ARGS zvc ${ZVC_DEFAULT} --charge -1.33e-4 --plane yz --offset -42
                      --resolution 16,16 --backend cpu --json
                 STDOUT "\"normal_axis\": \"x\",\n +\"offset_m\": -42\\.0,.*\"charge_to_mass_C_kg\": -0\\.0001")
eglider_cli_case(zvc_summary CODE 0
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --plane xz --extent -100,150,-60,60
                      --resolution 50,24 --backend cpu
                 STDOUT "field +SYNTHETIC.*map +xz plane at y = 0 m: x \\[-100, 150\\] m x z \\[-60, 60\\] m, 50 x 24 pixels.*C = \\|v\\|\\^2 \\+ 2U.*masked +[0-9]+ pixels inside the body, [1-9][0-9]* outside the field domain.*equilibria +[0-9]+ in the plane")
eglider_cli_case(zvc_out_file CODE 0
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --resolution 40,30 --backend cpu
                      --out ${EGLIDER_CLI_OUT}/zvc.h5
                 STDOUT "output +.*zvc.h5" FILE ${EGLIDER_CLI_OUT}/zvc.h5)

eglider_cli_case(zvc_charge_and_qm CODE 2
                 ARGS zvc ${ZVC_DEFAULT} --charge 1e-6 --qm 1e-6 --out ${ZVC_BAD}
                 STDERR "exactly one of --charge Q .* and --qm" NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_no_charge CODE 2 ARGS zvc ${ZVC_DEFAULT} --out ${ZVC_BAD}
                 STDERR "exactly one of --charge Q .* and --qm" NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_qm_not_a_number CODE 2 ARGS zvc ${ZVC_DEFAULT} --qm abc --out ${ZVC_BAD}
                 STDERR "--qm 'abc': expected a finite charge-to-mass ratio" NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_resolution_too_small CODE 2
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --resolution 1,64 --out ${ZVC_BAD}
                 STDERR "--resolution '1,64': expected NX,NY, two whole numbers from 2 to 16384"
                 NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_resolution_too_large CODE 2
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --resolution 64,16385 --out ${ZVC_BAD}
                 STDERR "--resolution '64,16385'.*16384" NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_resolution_one_number CODE 2
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --resolution 64 --out ${ZVC_BAD}
                 STDERR "--resolution '64': expected NX,NY" NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_extent_three_numbers CODE 2
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --extent -10,10,5 --out ${ZVC_BAD}
                 STDERR "--extent '-10,10,5': expected 4 numbers X0,X1,Y0,Y1" NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_extent_empty CODE 2
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --extent 10,-10,0,5 --out ${ZVC_BAD}
                 STDERR "--extent '10,-10,0,5':.*X0 < X1 and Y0 < Y1" NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_unknown_plane CODE 2
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --plane xw --out ${ZVC_BAD}
                 STDERR "--plane 'xw': use xy, xz or yz" NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_unknown_backend CODE 2
                 ARGS zvc ${ZVC_DEFAULT} --qm ${ZVC_QM} --backend tpu --out ${ZVC_BAD}
                 STDERR "--backend" NO_FILE ${ZVC_BAD})
eglider_cli_case(zvc_bad_campaign CODE 2
                 ARGS zvc ${EGLIDER_CLI_DATA}/unknown_key.toml --qm ${ZVC_QM} --out ${ZVC_BAD}
                 STDERR "spacecraft.chrage" NO_FILE ${ZVC_BAD})
