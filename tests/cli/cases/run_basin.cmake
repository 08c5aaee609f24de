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
eglider_cli_case(run_basin_resume CODE 2
                 ARGS run campaigns/basin-default.toml --resume
                      --out ${EGLIDER_CLI_OUT}/basin_resume.h5
                 STDERR "--resume: not used with a basin campaign"
                 NO_FILE ${EGLIDER_CLI_OUT}/basin_resume.h5)
eglider_cli_case(run_chunk_not_power_of_two CODE 2
                 ARGS run campaigns/reference.toml --samples 10 --chunk-samples 1000
                      --out ${EGLIDER_CLI_OUT}/chunk_1000.h5
                 STDERR "--chunk-samples 1000: must be a power of two from 64 to 4194304"
                 NO_FILE ${EGLIDER_CLI_OUT}/chunk_1000.h5)
eglider_cli_case(run_shard_out_of_range CODE 2
                 ARGS run campaigns/reference.toml --samples 10 --shard 3/3
                      --out ${EGLIDER_CLI_OUT}/shard_3of3.h5
                 STDERR "--shard '3/3': expected I/N, the I-th of N shards, 0 <= I < N"
                 NO_FILE ${EGLIDER_CLI_OUT}/shard_3of3.h5)
