# Writes build_info.h with the commit the sources are at when the build runs (not when it was
# configured), "-dirty" when tracked files differ from it, so that every output names what built
# it. configure_file leaves the file untouched when nothing changed: no needless recompiles.
#   cmake -DSOURCE_DIR=... -DINPUT=build_info.h.in -DOUTPUT=build_info.h -DVERSION=... -P write-build-info.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE EGLIDER_GIT_SHA OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT EGLIDER_GIT_SHA)
  set(EGLIDER_GIT_SHA "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no
                  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE changes ERROR_QUIET)
  if(changes)
    string(APPEND EGLIDER_GIT_SHA "-dirty")
  endif()
endif()
set(PROJECT_VERSION ${VERSION})
configure_file(${INPUT} ${OUTPUT} @ONLY)
