# Read by ctest after the discovered report_host_tests: the statistics over non-finite data once
# hung (Kaplan-Meier never advanced past a NaN time), so these tests get a deadline that makes a
# regression fail instead of stalling CI. Each takes well under a second.
set_tests_properties(
  "report_host_tests:Kaplan-Meier leaves out and counts NaN and infinite times"
  "report_host_tests:Kaplan-Meier of only NaN times is an empty curve"
  "report_host_tests:A report over NaN hold times and infinite parameters finishes and says so"
  PROPERTIES TIMEOUT 30)
