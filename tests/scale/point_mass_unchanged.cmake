# Point-mass campaigns give, bit for bit, the results they gave before spherical-harmonics gravity
# and the rotating body existed: data/point_mass_*_golden.h5 were written by the build just before
# that change (g++ 12, x86-64, Debian 12) with the commands below; results_equal compares every
# /samples dataset and the outcome counts. A dopri5 campaign without a field (reference) and an
# RK4 one with a uniform field (uniform-field-hover).
include(${CMAKE_CURRENT_LIST_DIR}/scale_common.cmake)
foreach(pair "reference;point_mass_reference_golden" "uniform-field-hover;point_mass_uniform_rk4_golden")
  list(GET pair 0 campaign)
  list(GET pair 1 golden)
  run_eglider(EXPECT 0
              COMMAND ${EGLIDER} run ${SOURCE_DIR}/campaigns/${campaign}.toml --samples 64 --seed 7
                      --backend cpu --threads 2 --no-report --quiet --out ${OUT}/${campaign}.h5)
  require_equal(${CMAKE_CURRENT_LIST_DIR}/data/${golden}.h5 ${OUT}/${campaign}.h5)
endforeach()
