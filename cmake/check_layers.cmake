# Fails when a file of one layer includes a layer it may not use.
#
#   cmake [-DHEXCOMB_SOURCE_ROOT=DIR] -P cmake/check_layers.cmake
#
# Scans every header and source under DIR/include/hexcomb/<layer>/ and
# DIR/src/<layer>/ (DIR defaults to the project) and resolves each #include
# to the layer it names: "hexcomb/<layer>/...", a relative "../<layer>/..."
# or "<layer>/..." (a layer's folder reached through some include path).  The
# allowed layers are cmake/HexcombLayers.cmake's table.  Every violation is
# reported as FILE:LINE with the layer that may not be used; a folder that is
# no layer of the table fails too, so a new layer cannot escape the rules.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/HexcombLayers.cmake)
if(NOT DEFINED HEXCOMB_SOURCE_ROOT)
  get_filename_component(HEXCOMB_SOURCE_ROOT ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)
endif()
set(layers ${HEXCOMB_LAYERS} cli)

set(problems)
foreach(top include/hexcomb src)
  file(GLOB folders LIST_DIRECTORIES true RELATIVE ${HEXCOMB_SOURCE_ROOT}/${top} ${HEXCOMB_SOURCE_ROOT}/${top}/*)
  foreach(folder ${folders})
    if(IS_DIRECTORY ${HEXCOMB_SOURCE_ROOT}/${top}/${folder} AND NOT folder IN_LIST layers)
      list(APPEND problems "${top}/${folder}/: not a layer of cmake/HexcombLayers.cmake")
    endif()
  endforeach()
endforeach()

foreach(layer ${layers})
  set(allowed ${layer} ${HEXCOMB_LAYER_USES_${layer}})
  file(GLOB_RECURSE files RELATIVE ${HEXCOMB_SOURCE_ROOT}
       ${HEXCOMB_SOURCE_ROOT}/include/hexcomb/${layer}/*.hpp ${HEXCOMB_SOURCE_ROOT}/include/hexcomb/${layer}/*.h
       ${HEXCOMB_SOURCE_ROOT}/src/${layer}/*.hpp ${HEXCOMB_SOURCE_ROOT}/src/${layer}/*.h
       ${HEXCOMB_SOURCE_ROOT}/src/${layer}/*.cpp)
  list(SORT files)
  foreach(file ${files})
    file(STRINGS ${HEXCOMB_SOURCE_ROOT}/${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]")
    set(content)
    set(searched_from 0)
    foreach(line_text IN LISTS includes)
      if(NOT line_text MATCHES "#[ \t]*include[ \t]*[\"<]([^\">]*)[\">]")
        continue()
      endif()
      set(path ${CMAKE_MATCH_1})
      set(used)
      if(path MATCHES "(^|/)hexcomb/([a-z_]+)/")
        set(used ${CMAKE_MATCH_2})
      elseif(path MATCHES "^(\\.\\./)+([a-z_]+)/")
        set(used ${CMAKE_MATCH_2})
      elseif(path MATCHES "^(\\./)?([a-z_]+)/")
        set(used ${CMAKE_MATCH_2})
      endif()
      if(NOT used OR NOT used IN_LIST layers OR used IN_LIST allowed)
        continue()
      endif()
      # The line number, only for a violation: the include line's first
      # occurrence after the previous one found.
      if(NOT content)
        file(READ ${HEXCOMB_SOURCE_ROOT}/${file} content)
      endif()
      string(SUBSTRING "${content}" ${searched_from} -1 rest)
      string(FIND "${rest}" "${line_text}" at)
      math(EXPR at "${searched_from} + ${at}")
      math(EXPR searched_from "${at} + 1")
      string(SUBSTRING "${content}" 0 ${at} before)
      string(REGEX MATCHALL "\n" newlines "${before}")
      list(LENGTH newlines line)
      math(EXPR line "${line} + 1")
      string(REPLACE ";" " " may "${HEXCOMB_LAYER_USES_${layer}}")
      if(NOT may)
        set(may "no other layer")
      endif()
      list(APPEND problems "${file}:${line}: layer ${layer} includes \"${path}\" of layer ${used} (${layer} may use: ${may})")
    endforeach()
  endforeach()
endforeach()

if(problems)
  list(LENGTH problems count)
  # Indented lines are printed as they are, not re-wrapped.
  list(JOIN problems "\n  " text)
  message(FATAL_ERROR "${count} include(s) against the layering (cmake/HexcombLayers.cmake):\n  ${text}\n")
endif()
