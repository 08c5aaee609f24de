# eglider run: checks made before any sample runs.
eglider_cli_case(run_unwritable_out CODE 2
                 ARGS run campaigns/reference.toml --samples 10 --out /nonexistent-dir/r.h5
                 STDERR "cannot write '/nonexistent-dir/r.h5'")
eglider_cli_case(run_basin_with_samples CODE 2
                 ARGS run campaigns/basin-default.toml --samples 10
                      --out ${EGLIDER_CLI_OUT}/basin_samples.h5
                 STDERR "--samples: not used with a basin campaign"
                 NO_FILE ${EGLIDER_CLI_OUT}/basin_samples.h5)
eglider_cli_case(validate_basin CODE 0 ARGS validate campaigns/basin-default.toml
                 STDOUT "\"kind\": \"basin\"")
