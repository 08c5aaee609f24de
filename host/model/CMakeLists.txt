# Campaign settings -> models: the campaign file loader and its validation, the factories that
# build the plain-data models, dispersion plans and the campaign's field.
# The built-in default campaign is campaigns/default.toml, compiled in so `eglider run` works
# from any directory.
file(READ ${CMAKE_SOURCE_DIR}/campaigns/default.toml EGLIDER_DEFAULT_CAMPAIGN)
configure_file(default_campaign.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_campaign.h
               @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_SOURCE_DIR}/campaigns/default.toml)
file(GLOB EGLIDER_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Boost.Math (header-only): the Gauss-Legendre nodes of the shape-harmonics quadrature.
eglider_add_layer(eglider_model SOURCES ${EGLIDER_MODEL_SOURCES}
                  PUBLIC eglider_fields tomlplusplus::tomlplusplus Eigen3::Eigen
                  PRIVATE Boost::headers)
target_include_directories(eglider_model PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
