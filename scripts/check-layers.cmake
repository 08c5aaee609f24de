# Fails when an #include points up the layers of docs/architecture.md. Run by the build (target
# eglider_layer_check) and by ctest (tests/layers):
#   cmake -DEGLIDER_SOURCE_DIR=TREE -P scripts/check-layers.cmake
# A file belongs to the layer of the longest folder below that holds it; it may include its own
# layer and those named after it. Quoted includes without a folder are generated headers, each
# owned by one layer.
cmake_minimum_required(VERSION 3.24)
if(NOT EGLIDER_SOURCE_DIR)
  message(FATAL_ERROR "check-layers: set -DEGLIDER_SOURCE_DIR=<source tree>")
endif()

# Bottom to top. "layer|may also include (space-separated)".
set(layer_rules
    "kernels|"
    "kernels/gpu|kernels"
    "host/base|"
    "fields|kernels host/base"
    "host/model|kernels host/base fields"
    "host/engine|kernels kernels/gpu host/base fields host/model"
    "analysis|kernels kernels/gpu host/base fields host/model host/engine"
    "host/outputs|kernels kernels/gpu host/base fields host/model host/engine analysis"
    "host/campaign|kernels kernels/gpu host/base fields host/model host/engine analysis host/outputs"
    "analysis/report/plot|"
    "analysis/report|kernels kernels/gpu host/base fields host/model host/engine analysis host/outputs analysis/report/plot"
    "host/cli|kernels kernels/gpu host/base fields host/model host/engine analysis host/outputs host/campaign analysis/report/plot analysis/report")
set(generated_headers "build_info.h|host/base" "default_campaign.h|host/model")

set(layers "")
foreach(rule IN LISTS layer_rules)
  string(REPLACE "|" ";" parts "${rule}")
  list(GET parts 0 layer)
  list(LENGTH parts n)
  set(allowed "${layer}")
  if(n GREATER 1)
    list(GET parts 1 below)
    string(REPLACE " " ";" below "${below}")
    list(APPEND allowed ${below})
  endif()
  list(APPEND layers "${layer}")
  set("allowed_${layer}" "${allowed}")
endforeach()

# The layer of a path relative to the tree: the longest layer folder that is a prefix of it.
function(layer_of path out)
  set(best "")
  string(LENGTH "" best_length)
  foreach(layer IN LISTS layers)
    string(LENGTH "${layer}/" length)
    string(SUBSTRING "${path}" 0 ${length} head)
    if(head STREQUAL "${layer}/" AND length GREATER best_length)
      set(best "${layer}")
      set(best_length ${length})
    endif()
  endforeach()
  set(${out} "${best}" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE sources RELATIVE "${EGLIDER_SOURCE_DIR}"
     "${EGLIDER_SOURCE_DIR}/kernels/*.h" "${EGLIDER_SOURCE_DIR}/kernels/*.cuh"
     "${EGLIDER_SOURCE_DIR}/kernels/*.cpp" "${EGLIDER_SOURCE_DIR}/kernels/*.cu"
     "${EGLIDER_SOURCE_DIR}/fields/*.h" "${EGLIDER_SOURCE_DIR}/fields/*.cpp"
     "${EGLIDER_SOURCE_DIR}/host/*.h" "${EGLIDER_SOURCE_DIR}/host/*.cpp"
     "${EGLIDER_SOURCE_DIR}/analysis/*.h" "${EGLIDER_SOURCE_DIR}/analysis/*.cpp")
list(SORT sources)

set(violations 0)
foreach(source IN LISTS sources)
  layer_of("${source}" from)
  if(from STREQUAL "")
    message(SEND_ERROR "check-layers: ${source}: in no layer; add its folder to scripts/check-layers.cmake and docs/architecture.md")
    math(EXPR violations "${violations} + 1")
    continue()
  endif()
  file(STRINGS "${EGLIDER_SOURCE_DIR}/${source}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*$" "\\1" target "${line}")
    if(NOT target MATCHES "/")
      set(owner "")
      foreach(entry IN LISTS generated_headers)
        string(REPLACE "|" ";" parts "${entry}")
        list(GET parts 0 name)
        if(name STREQUAL target)
          list(GET parts 1 owner)
        endif()
      endforeach()
      if(owner STREQUAL "")
        message(SEND_ERROR "check-layers: ${source}: #include \"${target}\": name the header by its path from the source root")
        math(EXPR violations "${violations} + 1")
        continue()
      endif()
      set(to "${owner}")
    else()
      layer_of("${target}" to)
      if(to STREQUAL "")
        message(SEND_ERROR "check-layers: ${source}: #include \"${target}\" is in no layer")
        math(EXPR violations "${violations} + 1")
        continue()
      endif()
    endif()
    list(FIND "allowed_${from}" "${to}" found)
    if(found EQUAL -1)
      string(REPLACE ";" ", " allowed_text "${allowed_${from}}")
      message(SEND_ERROR "check-layers: ${source}: #include \"${target}\" points up from layer ${from} to ${to}; ${from} may include only ${allowed_text} (docs/architecture.md)")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
endforeach()

list(LENGTH sources checked)
if(violations GREATER 0)
  message(FATAL_ERROR "check-layers: ${violations} include(s) break the layering of ${checked} files")
endif()
message(STATUS "check-layers: ${checked} files include only downward")
