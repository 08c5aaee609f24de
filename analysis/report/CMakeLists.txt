# The statistical HTML report: statistics, campaign and analysis sections, the page.
file(GLOB EGLIDER_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
eglider_add_layer(eglider_report SOURCES ${EGLIDER_REPORT_SOURCES}
                  PUBLIC eglider_outputs eglider_plot PRIVATE Boost::headers)
