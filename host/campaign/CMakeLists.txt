# The streamed campaign run: chunks committed to the results file, resume, shards and MPI ranks.
file(GLOB EGLIDER_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
eglider_add_layer(eglider_campaign SOURCES ${EGLIDER_CAMPAIGN_SOURCES} PUBLIC eglider_outputs)
if(EGLIDER_WITH_MPI)
  target_link_libraries(eglider_campaign PRIVATE MPI::MPI_CXX)
  target_compile_definitions(eglider_campaign PRIVATE EGLIDER_HAVE_MPI)
endif()
