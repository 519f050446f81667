# The layer check run on tests/layers/upward/, a tree with deliberate
# violations: it must fail and name each one (file, line, forbidden layer),
# and nothing that the rules allow.
#   cmake -DCHECK=cmake/check_layers.cmake -DFIXTURE=tests/layers/upward -P expect_violations.cmake
execute_process(COMMAND ${CMAKE_COMMAND} -DHEXCOMB_SOURCE_ROOT=${FIXTURE} -P ${CHECK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(out "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "the layer check passed a tree with upward includes:\n${out}")
endif()
set(expected
  "include/hexcomb/volume/upward.hpp:4: layer volume includes \"hexcomb/strategy/search.hpp\" of layer strategy (volume may use: kernel surface)"
  "src/volume/twice.cpp:2: layer volume includes \"hexcomb/strategy/search.hpp\" of layer strategy"
  "src/volume/twice.cpp:4: layer volume includes \"hexcomb/strategy/search.hpp\" of layer strategy"
  "src/repair/sibling.cpp:5: layer repair includes \"hexcomb/geometry/embedding.hpp\" of layer geometry (repair may use: kernel surface volume)"
  "src/io/relative.cpp:3: layer io includes \"../strategy/cavity.hpp\" of layer strategy"
  "src/strategy/coordinates.cpp:3: layer strategy includes \"hexcomb/geometry/embedding.hpp\" of layer geometry (strategy may use: kernel surface volume repair)"
  "src/extra/: not a layer of cmake/HexcombLayers.cmake"
  "7 include(s) against the layering")
foreach(line IN LISTS expected)
  string(FIND "${out}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the layer check did not report\n  ${line}\nit printed:\n${out}")
  endif()
endforeach()
# What the rules allow is not reported: own layer, layers below, a sibling
# folder's own header.
foreach(allowed "kernel/below.hpp" "strategy/allowed.cpp" "mesher/allowed.cpp" "coordinates.cpp:2" "src/extra/unlisted.cpp" ":3: layer volume" "sibling.cpp:2" "sibling.cpp:4")
  string(FIND "${out}" "${allowed}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the layer check reported an allowed include (${allowed}):\n${out}")
  endif()
endforeach()
