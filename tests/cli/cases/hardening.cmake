# Bad input from a hostile user (docs/errors.md): every case exits 2 with one line that names
# the file, key or option and what would be valid, and writes nothing.
set(HARD_OUT ${EGLIDER_CLI_OUT}/hardening)
file(MAKE_DIRECTORY ${HARD_OUT} ${HARD_OUT}/a_directory.h5)
# Campaigns under names that collide with outputs: an .h5 one (so the extension check passes and
# only the identity check can refuse it) and one named like the report of a results file.
configure_file(${EGLIDER_CLI_DATA}/minimal.toml ${HARD_OUT}/campaign.h5 COPYONLY)
configure_file(${EGLIDER_CLI_DATA}/minimal.toml ${HARD_OUT}/same.html COPYONLY)
configure_file(${EGLIDER_CLI_DATA}/minimal.toml ${HARD_OUT}/csv_input.toml COPYONLY)

# No output is ever one of the inputs.
eglider_cli_case(out_is_campaign CODE 2
                 ARGS run ${HARD_OUT}/campaign.h5 --backend cpu --samples 5 --quiet
                      --out ${HARD_OUT}/campaign.h5
                 STDERR "--out '.*campaign\\.h5' is the campaign file '.*campaign\\.h5': an output never replaces an input")
set_tests_properties(cli:out_is_campaign PROPERTIES FIXTURES_SETUP hardening_campaign_kept)
# The campaign refused above is still the TOML it was.
eglider_cli_case(out_is_campaign_kept CODE 0 ARGS validate ${HARD_OUT}/campaign.h5
                 STDOUT "\"mass\": 1\\.33")
set_tests_properties(cli:out_is_campaign_kept PROPERTIES FIXTURES_REQUIRED hardening_campaign_kept)
eglider_cli_case(out_report_is_campaign CODE 2
                 ARGS run ${HARD_OUT}/same.html --backend cpu --samples 5 --quiet
                      --out ${HARD_OUT}/same.h5
                 STDERR "the report of --out '.*same\\.html' is the campaign file"
                 NO_FILE ${HARD_OUT}/same.h5)
eglider_cli_case(out_is_campaign_with_dot_path CODE 2
                 ARGS compare ${HARD_OUT}/campaign.h5 --samples 5
                      --out ${HARD_OUT}/../hardening/./campaign.h5
                 STDERR "is the campaign file")
eglider_cli_case(csv_is_campaign CODE 2
                 ARGS propagate ${HARD_OUT}/csv_input.toml --csv ${HARD_OUT}/csv_input.toml
                 STDERR "--csv '.*csv_input\\.toml' is the campaign file")
eglider_cli_case(zvc_out_is_campaign CODE 2
                 ARGS zvc ${HARD_OUT}/campaign.h5 --qm 1e-6 --out ${HARD_OUT}/campaign.h5
                 STDERR "is the campaign file")
eglider_cli_case(equilibria_out_is_campaign CODE 2
                 ARGS equilibria ${HARD_OUT}/campaign.h5 --qm 1e-6 --out ${HARD_OUT}/campaign.h5
                 STDERR "is the campaign file")
eglider_cli_case(hover_out_is_campaign CODE 2
                 ARGS hover ${HARD_OUT}/campaign.h5 --out ${HARD_OUT}/campaign.h5
                 STDERR "is the campaign file")
eglider_cli_case(field_convert_onto_itself CODE 2
                 ARGS field convert ${EGLIDER_CLI_DATA}/small_field.csv
                      ${EGLIDER_CLI_DATA}/../data/small_field.csv
                 STDERR "output '.*small_field\\.csv' is the input field file")
eglider_cli_case(report_onto_results CODE 2
                 ARGS report ${HARD_OUT}/campaign.h5 --out ${HARD_OUT}/campaign.h5
                 STDERR "report output '.*campaign\\.h5' is the results file '.*campaign\\.h5'")

# --out: a directory and a wrong extension are refused before anything runs.
eglider_cli_case(run_out_directory CODE 2
                 ARGS run ${EGLIDER_CLI_DATA}/minimal.toml --backend cpu --samples 5 --quiet
                      --out ${HARD_OUT}/a_directory.h5
                 STDERR "cannot write '.*a_directory\\.h5': it is a directory; give a file name")
eglider_cli_case(zvc_out_not_h5 CODE 2
                 ARGS zvc campaigns/default.toml --qm 1e-6 --out ${HARD_OUT}/z.txt
                 STDERR "--out '.*z\\.txt': this output is an HDF5 file; give it the extension \\.h5"
                 NO_FILE ${HARD_OUT}/z.txt)
eglider_cli_case(equilibria_out_not_h5 CODE 2
                 ARGS equilibria campaigns/default.toml --qm 1e-6 --out ${HARD_OUT}/e.txt
                 STDERR "extension \\.h5" NO_FILE ${HARD_OUT}/e.txt)
eglider_cli_case(hover_out_not_h5 CODE 2
                 ARGS hover campaigns/default.toml --out ${HARD_OUT}/h.txt
                 STDERR "extension \\.h5" NO_FILE ${HARD_OUT}/h.txt)
eglider_cli_case(run_out_not_h5 CODE 2
                 ARGS run ${EGLIDER_CLI_DATA}/minimal.toml --samples 5 --out ${HARD_OUT}/r.txt
                 STDERR "extension \\.h5" NO_FILE ${HARD_OUT}/r.txt)

# --seed: the full unsigned 64-bit range, exactly.
eglider_cli_case(seed_largest CODE 0
                 ARGS run ${EGLIDER_CLI_DATA}/minimal.toml --backend cpu --samples 2 --json
                      --no-report --seed 18446744073709551615 --out ${HARD_OUT}/seed_max.h5
                 STDOUT "\"seed\": 18446744073709551615" FILE ${HARD_OUT}/seed_max.h5)
eglider_cli_case(seed_zero CODE 0
                 ARGS run ${EGLIDER_CLI_DATA}/minimal.toml --backend cpu --samples 2 --json
                      --no-report --seed 0 --out ${HARD_OUT}/seed_zero.h5
                 STDOUT "\"seed\": 0," FILE ${HARD_OUT}/seed_zero.h5)
foreach(bad 18446744073709551616 -1 1.5 abc 99999999999999999999999 " 7" 0x10)
  string(MAKE_C_IDENTIFIER "${bad}" id)
  eglider_cli_case(seed_refused_${id} CODE 2
                   ARGS run ${EGLIDER_CLI_DATA}/minimal.toml --samples 2 "--seed=${bad}"
                        --out ${HARD_OUT}/seed_bad.h5
                   STDERR "--seed: must be a whole number from 0 to 18446744073709551615 \\(got"
                   NO_FILE ${HARD_OUT}/seed_bad.h5)
endforeach()

# Every number on the command line is finite.
eglider_cli_case(field_sample_at_nan CODE 2
                 ARGS field sample ${EGLIDER_CLI_DATA}/small_field.csv --at nan,0,0
                 STDERR "--at.*finite number")
eglider_cli_case(field_body_center_inf CODE 2
                 ARGS field info ${EGLIDER_CLI_DATA}/small_field.csv --body-center inf,0,0
                 STDERR "--body-center.*finite number")
eglider_cli_case(zvc_offset_nan CODE 2
                 ARGS zvc campaigns/default.toml --qm 1e-6 --offset nan
                 STDERR "--offset.*finite number")
eglider_cli_case(hover_from_inf CODE 2 ARGS hover campaigns/default.toml --from=-inf
                 STDERR "--from.*finite number")

# Integers no double holds exactly, in number keys.
eglider_cli_case(mass_beyond_2_53 CODE 2 ARGS validate ${EGLIDER_CLI_DATA}/huge_integer_mass.toml
                 STDERR "huge_integer_mass\\.toml:7: spacecraft\\.mass: an integer beyond \\+-2\\^53")
eglider_cli_case(radius_most_negative_integer CODE 2
                 ARGS validate ${EGLIDER_CLI_DATA}/most_negative_integer_radius.toml
                 STDERR "most_negative_integer_radius\\.toml:4: body\\.radius: an integer beyond")
eglider_cli_case(position_element_beyond_2_53 CODE 2
                 ARGS validate ${EGLIDER_CLI_DATA}/huge_integer_position.toml
                 STDERR "huge_integer_position\\.toml:12: initial\\.position: element 1: an integer beyond \\+-2\\^53")

# Messages.
eglider_cli_case(unknown_command_named CODE 2 ARGS explode
                 STDERR "unknown command 'explode'; valid commands: propagate, validate, field, run, compare, equilibria, hover, zvc, report")
eglider_cli_case(unknown_command_close CODE 2 ARGS valdate
                 STDERR "unknown command 'valdate'; did you mean 'validate'\\?; valid commands: ")
eglider_cli_case(basin_resolution_got_once CODE 2
                 ARGS validate ${EGLIDER_CLI_DATA}/bad_basin_resolution.toml
                 STDERR "basin\\.resolution: expected 2 whole numbers of pixels from 2 to [0-9]+ \\(got [^()]*\\)\n$")

# validate refuses what run refuses: both go through one check of the plan run draws from.
eglider_cli_case(validate_list_of_300 CODE 2 ARGS validate ${EGLIDER_CLI_DATA}/list_of_300.toml
                 STDERR "list_of_300\\.toml:[0-9]+: dispersion\\[1\\]: the list values of all \\[\\[dispersion\\]\\] tables exceed the limit of 256")
eglider_cli_case(validate_truncated_50_sigma CODE 2
                 ARGS validate ${EGLIDER_CLI_DATA}/truncated_50_sigma.toml
                 STDERR "truncated_50_sigma\\.toml:[0-9]+: dispersion\\[1\\]: \\[low, high\\] = \\[1\\.5, 1\\.6\\] lies more than")
eglider_cli_case(propagate_list_of_300 CODE 2
                 ARGS propagate ${EGLIDER_CLI_DATA}/list_of_300.toml STDERR "exceed the limit of 256")

# Dispersions that can draw an impossible value are refused up front (docs/dispersions.md).
eglider_cli_case(normal_mass_refused CODE 2
                 ARGS run ${EGLIDER_CLI_DATA}/normal_mass.toml --samples 5
                      --out ${HARD_OUT}/normal_mass.h5
                 STDERR "normal_mass\\.toml:[0-9]+: dispersion\\[1\\]: a normal distribution reaches every value, so it can draw spacecraft\\.mass <= 0; use lognormal"
                 NO_FILE ${HARD_OUT}/normal_mass.h5)
eglider_cli_case(uniform_mass_from_zero_refused CODE 2
                 ARGS validate ${EGLIDER_CLI_DATA}/uniform_mass_to_zero.toml
                 STDERR "dispersion\\[1\\]: it can draw spacecraft\\.mass = 0 \\(must be > 0\\)")
eglider_cli_case(lognormal_mass_accepted CODE 0
                 ARGS validate ${EGLIDER_CLI_DATA}/lognormal_mass.toml STDOUT "lognormal")

# Memory: allocations sized by an input are estimated and refused past --max-memory. A streamed
# run needs its chunks, not its samples: 10^10 samples are not refused (one shard of 100 runs),
# while 2^22-sample chunks (about 1.7 GB) are, under a 256 MiB limit.
eglider_cli_case(samples_10_to_the_10_accepted CODE 0
                 ARGS run ${EGLIDER_CLI_DATA}/minimal.toml --samples 10000000000
                      --shard 0/100000000 --no-report --quiet --out ${HARD_OUT}/huge_shard.h5
                 STDOUT "samples   100 " FILE ${HARD_OUT}/huge_shard.h5)
eglider_cli_case(chunk_beyond_memory CODE 2
                 ARGS run ${EGLIDER_CLI_DATA}/minimal.toml --samples 10000000000
                      --chunk-samples 4194304 --max-memory 256M --out ${HARD_OUT}/huge.h5
                 STDERR "--samples 10000000000 needs [0-9]+ bytes \\([0-9.e+]+ GiB\\), more than the memory limit of 268435456 bytes"
                 NO_FILE ${HARD_OUT}/huge.h5)
eglider_cli_case(max_memory_small CODE 2
                 ARGS run ${EGLIDER_CLI_DATA}/minimal.toml --samples 100000 --max-memory 1M
                      --out ${HARD_OUT}/small_limit.h5
                 STDERR "--samples 100000 needs [0-9]+ bytes .*memory limit of 1048576 bytes"
                 NO_FILE ${HARD_OUT}/small_limit.h5)
eglider_cli_case(max_memory_not_a_size CODE 2
                 ARGS run ${EGLIDER_CLI_DATA}/minimal.toml --max-memory lots
                 STDERR "--max-memory: expected a size in bytes")
eglider_cli_case(field_nodes_beyond_memory CODE 2
                 ARGS field generate --model uniform --grid full --extent 0,600,0,600,0,600
                      --spacing 1 --max-memory 64M --out ${HARD_OUT}/big_field.h5
                 STDERR "a grid of 601 x 601 x 601 nodes needs [0-9]+ bytes"
                 NO_FILE ${HARD_OUT}/big_field.h5)
eglider_cli_case(zvc_resolution_beyond_memory CODE 2
                 ARGS zvc campaigns/default.toml --qm 1e-6 --resolution 16384,16384
                      --max-memory 64M --out ${HARD_OUT}/big_map.h5
                 STDERR "--resolution 16384,16384 needs [0-9]+ bytes .*memory limit of 67108864 bytes"
                 NO_FILE ${HARD_OUT}/big_map.h5)
eglider_cli_case(hover_sweep_beyond_memory CODE 2
                 ARGS hover campaigns/default.toml --points 1000000 --sweep radius=0.1,0.2,0.3
                      --max-memory 1M --out ${HARD_OUT}/big_hover.h5
                 STDERR "--points 1000000 for the campaign's curve and 3 --sweep values needs [0-9]+ bytes .*memory limit of 1048576 bytes"
                 NO_FILE ${HARD_OUT}/big_hover.h5)
eglider_cli_case(validate_dev_zero CODE 2 ARGS validate /dev/zero
                 STDERR "campaign file '/dev/zero': larger than the limit of 1048576 bytes")
eglider_cli_case(compare_beyond_memory CODE 2
                 ARGS compare ${EGLIDER_CLI_DATA}/minimal.toml --samples 100000 --max-memory 1M
                 STDERR "--samples 100000 needs [0-9]+ bytes .*memory limit of 1048576 bytes")

# A corrupt HDF5 file that crashes the HDF5 library (1.10.8) inside its parser: read in a child
# process (host/base/hdf5_probe.h), it is one line naming the file, exit 2, never a crash.
add_test(NAME cli:corrupt_hdf5_files
         COMMAND eglider_write_corrupt_hdf5 ${HARD_OUT}/corrupt_field.h5 format eglider-field
                 ${HARD_OUT}/corrupt_results.h5 format eglider-results)
set_tests_properties(cli:corrupt_hdf5_files PROPERTIES LABELS cli FIXTURES_SETUP corrupt_hdf5_files)
set(HARD_CRASHED "the HDF5 library failed reading this file \\(crashed with signal 11, Segmentation fault\\): it is corrupt")
eglider_cli_case(field_info_corrupt_hdf5 CODE 2 ARGS field info ${HARD_OUT}/corrupt_field.h5
                 STDERR "^eglider: error: [^\n]*corrupt_field\\.h5: ${HARD_CRASHED}\n$")
eglider_cli_case(report_corrupt_hdf5 CODE 2
                 ARGS report ${HARD_OUT}/corrupt_results.h5 --out ${HARD_OUT}/corrupt.html
                 STDERR "^eglider: error: [^\n]*corrupt_results\\.h5: ${HARD_CRASHED}\n$"
                 NO_FILE ${HARD_OUT}/corrupt.html)
set_tests_properties(cli:field_info_corrupt_hdf5 cli:report_corrupt_hdf5
                     PROPERTIES FIXTURES_REQUIRED corrupt_hdf5_files)
