# `eglider report` and the report `eglider run` writes: the files, the stdout lines, and bad
# input (exit 2 naming the file, no HTML or JSON left behind).
set(REPORT_OUT ${EGLIDER_CLI_OUT}/report)
file(MAKE_DIRECTORY ${REPORT_OUT})

# A results file without a report, and a field file (an eglider output that is not results),
# made once for the cases that read them.
eglider_cli_case(report_setup_results CODE 0
                 ARGS run tests/cli/data/pic_like.toml --backend cpu --samples 50 --quiet
                      --no-report --out ${REPORT_OUT}/results.h5
                 STDOUT "results +.*results.h5" FILE ${REPORT_OUT}/results.h5
                 NO_FILE ${REPORT_OUT}/results.html)
set_tests_properties(cli:report_setup_results PROPERTIES FIXTURES_SETUP report_results)
eglider_cli_case(report_setup_field CODE 0
                 ARGS field generate --model uniform --out ${REPORT_OUT}/field.h5
                 FILE ${REPORT_OUT}/field.h5)
set_tests_properties(cli:report_setup_field PROPERTIES FIXTURES_SETUP report_field)

eglider_cli_case(report_default_path CODE 0 ARGS report ${REPORT_OUT}/results.h5
                 STDOUT "report +.*results\\.html\njson +.*results\\.json\nsections +summary, outcomes, survival, distributions, drivers, reproducibility"
                 FILE ${REPORT_OUT}/results.json)
eglider_cli_case(report_out_json CODE 0
                 ARGS report ${REPORT_OUT}/results.h5 --out ${REPORT_OUT}/chosen.html --json
                 STDOUT "\"html\": \".*chosen\\.html\",\n +\"json\": \".*chosen\\.json\",.*\"hold_probability\": [01].*\"field_synthetic\": true"
                 FILE ${REPORT_OUT}/chosen.html)
eglider_cli_case(report_missing_file CODE 2
                 ARGS report ${REPORT_OUT}/no_such_results.h5 --out ${REPORT_OUT}/missing.html
                 STDERR "cannot open '.*no_such_results.h5'" NO_FILE ${REPORT_OUT}/missing.html)
eglider_cli_case(report_not_hdf5 CODE 2
                 ARGS report tests/cli/data/minimal.toml --out ${REPORT_OUT}/toml.html
                 STDERR "minimal.toml' is not an HDF5 file" NO_FILE ${REPORT_OUT}/toml.html)
eglider_cli_case(report_field_file CODE 2
                 ARGS report ${REPORT_OUT}/field.h5 --out ${REPORT_OUT}/field.html
                 STDERR "field.h5' is an eglider-field file, not an eglider results file"
                 NO_FILE ${REPORT_OUT}/field.html)
eglider_cli_case(report_no_results CODE 2 ARGS report)
eglider_cli_case(report_unwritable CODE 2
                 ARGS report ${REPORT_OUT}/results.h5 --out /nonexistent-dir/r.html
                 STDERR "cannot write '/nonexistent-dir/r.html'")
set_tests_properties(cli:report_default_path cli:report_out_json cli:report_unwritable
                     PROPERTIES FIXTURES_REQUIRED report_results)
set_tests_properties(cli:report_field_file PROPERTIES FIXTURES_REQUIRED report_field)

# eglider run: the report beside the results, named on stdout and in --json.
eglider_cli_case(run_writes_report CODE 0
                 ARGS run tests/cli/data/pic_like.toml --backend cpu --samples 20 --quiet
                      --out ${REPORT_OUT}/run.h5
                 STDOUT "results +.*run\\.h5\nreport +.*run\\.html" FILE ${REPORT_OUT}/run.html)
eglider_cli_case(run_report_json_key CODE 0
                 ARGS run tests/cli/data/pic_like.toml --backend cpu --samples 20 --json
                      --out ${REPORT_OUT}/run_json.h5
                 STDOUT "\"output\": \".*run_json\\.h5\",\n +\"report\": \".*run_json\\.html\""
                 FILE ${REPORT_OUT}/run_json.json)
eglider_cli_case(run_no_report CODE 0
                 ARGS run tests/cli/data/pic_like.toml --backend cpu --samples 20 --json
                      --no-report --out ${REPORT_OUT}/bare.h5
                 STDOUT "\"report\": null" FILE ${REPORT_OUT}/bare.h5
                 NO_FILE ${REPORT_OUT}/bare.html)
