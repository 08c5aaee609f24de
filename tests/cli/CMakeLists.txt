# Command-line behaviour: exit codes, one-line diagnostics, no partial result files.
set(EGLIDER_CLI_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(EGLIDER_CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${EGLIDER_CLI_OUT})

function(eglider_cli_case name)
  cmake_parse_arguments(ARG "" "CODE;STDOUT;STDERR;NO_FILE;FILE" "ARGS" ${ARGN})
  # Arguments travel joined by '|': a ';' list would be split into separate ctest arguments.
  string(REPLACE ";" "|" joined_args "${ARG_ARGS}")
  set(defs -DEGLIDER=$<TARGET_FILE:eglider> "-DARGS=${joined_args}" -DEXPECT_CODE=${ARG_CODE}
      -DWORKDIR=${CMAKE_SOURCE_DIR})
  foreach(key STDOUT STDERR NO_FILE FILE)
    if(DEFINED ARG_${key})
      list(APPEND defs "-DEXPECT_${key}=${ARG_${key}}")
    endif()
  endforeach()
  add_test(NAME cli:${name} COMMAND ${CMAKE_COMMAND} ${defs} -P
           ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_case.cmake)
  set_tests_properties(cli:${name} PROPERTIES LABELS cli)
endfunction()

eglider_cli_case(help CODE 0 ARGS --help STDOUT "propagate")
eglider_cli_case(version CODE 0 ARGS --version STDOUT "eglider [0-9]+\\.[0-9]+\\.[0-9]+")
eglider_cli_case(no_subcommand CODE 2 ARGS "")
eglider_cli_case(unknown_subcommand CODE 2 ARGS frobnicate)
eglider_cli_case(unknown_option CODE 2 ARGS propagate campaigns/reference.toml --frob)
eglider_cli_case(every_without_csv CODE 2 ARGS propagate campaigns/reference.toml --every 5)
eglider_cli_case(every_zero CODE 2
                 ARGS propagate campaigns/reference.toml --csv ${EGLIDER_CLI_OUT}/zero.csv --every 0
                 NO_FILE ${EGLIDER_CLI_OUT}/zero.csv)
eglider_cli_case(missing_campaign CODE 2 ARGS propagate ${EGLIDER_CLI_DATA}/does_not_exist.toml
                 STDERR "does_not_exist.toml")
eglider_cli_case(unknown_key CODE 2 ARGS propagate ${EGLIDER_CLI_DATA}/unknown_key.toml
                 --csv ${EGLIDER_CLI_OUT}/unknown_key.csv
                 STDERR "unknown_key.toml:8: spacecraft.chrage: .*did you mean 'charge'"
                 NO_FILE ${EGLIDER_CLI_OUT}/unknown_key.csv)
eglider_cli_case(negative_mass CODE 2 ARGS propagate ${EGLIDER_CLI_DATA}/negative_mass.toml
                 STDERR "negative_mass.toml:6: spacecraft.mass: .*> 0")
eglider_cli_case(syntax_error CODE 2 ARGS validate ${EGLIDER_CLI_DATA}/syntax_error.toml
                 STDERR "syntax_error.toml:3:[0-9]+: TOML syntax error")
eglider_cli_case(inside_body CODE 2 ARGS propagate ${EGLIDER_CLI_DATA}/inside_body.toml
                 STDERR "inside_body.toml:[0-9]+: initial.position")
eglider_cli_case(unwritable_csv CODE 2
                 ARGS propagate ${EGLIDER_CLI_DATA}/minimal.toml --csv /nonexistent-dir/t.csv
                 STDERR "cannot write '/nonexistent-dir/t.csv'")
eglider_cli_case(validate_minimal CODE 0 ARGS validate ${EGLIDER_CLI_DATA}/minimal.toml
                 STDOUT "\"integrator\": \"dopri5\"")
eglider_cli_case(propagate_reference_json CODE 0 ARGS propagate campaigns/reference.toml --json
                 STDOUT "\"t_final\": 86400\\.0.*\"outcome\": \"completed\"")
eglider_cli_case(propagate_csv CODE 0
                 ARGS propagate ${EGLIDER_CLI_DATA}/minimal.toml --csv ${EGLIDER_CLI_OUT}/min.csv
                      --every 10
                 STDOUT "outcome +completed" FILE ${EGLIDER_CLI_OUT}/min.csv)
# Radial free fall from 50 m onto mu = 0.0017, R = 14 m: t = sqrt(r0^3/(2 mu)) (sqrt(u(1-u)) +
# acos(sqrt(u))), u = R/r0, gives 8865.868 s (computed independently with python3).
eglider_cli_case(impact_event_json CODE 0 ARGS propagate ${EGLIDER_CLI_DATA}/impact.toml --json
                 STDOUT "\"kind\": \"impact\",[^}]*\"t\": 8865\\.86[0-9]")
eglider_cli_case(every_not_a_number CODE 2
                 ARGS propagate campaigns/reference.toml --csv ${EGLIDER_CLI_OUT}/nan.csv --every abc
                 STDERR "--every: must be a whole number >= 1" NO_FILE ${EGLIDER_CLI_OUT}/nan.csv)
