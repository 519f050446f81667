# Small programs that use only the installed API (include/hexcomb/...), each
# run by ctest on a corpus input (label "example") so that they keep working.
foreach(name hexability mesh_and_certify sheet_edit)
  add_executable(example_${name} ${name}.cpp)
  target_compile_options(example_${name} PRIVATE ${HEXCOMB_WARNINGS})
  target_link_libraries(example_${name} PRIVATE hexcomb::hexcomb)
endforeach()

if(NOT HEXCOMB_BUILD_TESTS)
  return()
endif()

set(NAMED ${PROJECT_SOURCE_DIR}/corpus/named)
function(hexcomb_add_example test program pass)
  add_test(NAME example:${test} COMMAND example_${program} ${ARGN})
  # A regular expression over the whole output: every line it names must be
  # there, in order.  It replaces the exit code as the verdict, so it names
  # what a program prints only when the fact holds.
  set_tests_properties(example:${test} PROPERTIES LABELS example TIMEOUT 20 PASS_REGULAR_EXPRESSION "${pass}")
endfunction()

# The cube is hexable; its three chords of length 4 never cross themselves.
hexcomb_add_example(hexability:cube hexability
  "hexable: yes\n3 chords\n  chord 0: length 4, 0 self-intersections, surface disk\n  chord 1: length 4, 0 [^\n]*\n  chord 2: length 4, 0 "
  ${NAMED}/cube.txt)
# Schneiders' pyramid: a 24-chord with 8 self-intersections and an 8-chord.
hexcomb_add_example(hexability:pyramid hexability
  "hexable: yes\n2 chords\n  chord 0: length 24, 8 self-intersections, surface needs_decomposition[^\n]*\n  chord 1: length 8, 0 "
  ${NAMED}/schneiders_pyramid.txt)
# Valid closed surfaces that bound no hex mesh, each with its reason.
hexcomb_add_example(hexability:odd hexability "hexable: no\n  why not: [^\n]*odd" ${NAMED}/smallest_odd_3conn_F09.txt)
hexcomb_add_example(hexability:not_3_connected hexability "hexable: no\n  why not: [^\n]*not 3-connected"
  ${NAMED}/smallest_mindeg3_not3conn_F12.txt)

# The pyramid meshes with 48 hexes, 4 placed by the search and 44 a stored
# mesh of the cavity left (README, Meshing), and certifies against its quads.
hexcomb_add_example(mesh_and_certify:pyramid mesh_and_certify
  "48 hexes by search in [^\n]*; source: search and grown database\n  44 of them from a stored mesh\ncertified: yes, boundary equal to [^\n]*\nwritten to "
  ${NAMED}/schneiders_pyramid.txt ${CMAKE_CURRENT_BINARY_DIR}/pyramid.vtk)

# The 2x2x2 grid, as `hexcomb generate grid 2` writes it.
add_test(NAME example:grid2 COMMAND hexcomb_cli generate grid 2 -o ${CMAKE_CURRENT_BINARY_DIR}/grid2.vtk)
set_tests_properties(example:grid2 PROPERTIES LABELS example FIXTURES_SETUP example_grid2)
# A pillow around one hex: 6 new hexes, one per face; collapsed, the grid again.
hexcomb_add_example(sheet_edit:grid2_pillow sheet_edit
  "8 hexes -> 14 \\(\\+6 along the sheet, \\+0 in self-intersection columns, \\+0 at triple points\\)\nsheet [0-9]+ collapsed: 8 hexes, isomorphic to the input"
  ${CMAKE_CURRENT_BINARY_DIR}/grid2.vtk 0)
# Around two neighbouring hexes: one hex per face of their union (10).
hexcomb_add_example(sheet_edit:grid2_two_hexes sheet_edit
  "8 hexes -> 18 \\(\\+10 along the sheet[^\n]*\nsheet [0-9]+ collapsed: 8 hexes, isomorphic to the input"
  ${CMAKE_CURRENT_BINARY_DIR}/grid2.vtk 0 1)
# Two hexes meeting in one edge only: their interface is no immersed surface.
hexcomb_add_example(sheet_edit:grid2_diagonal sheet_edit "no sheet: the surface is not an immersion at vertex"
  ${CMAKE_CURRENT_BINARY_DIR}/grid2.vtk 0 3)
set_tests_properties(example:sheet_edit:grid2_pillow example:sheet_edit:grid2_two_hexes example:sheet_edit:grid2_diagonal
                     PROPERTIES FIXTURES_REQUIRED example_grid2)
# The pyramid's 38-hex mesh by the paper's recipe: a pillow around hex 5, and back.
hexcomb_add_example(sheet_edit:pyramid_recipe sheet_edit
  "38 hexes -> 44 [^\n]*\nsheet [0-9]+ collapsed: 38 hexes, isomorphic to the input"
  ${PROJECT_SOURCE_DIR}/corpus/arrangement/schneiders_pyramid_recipe_38.vtk 5)
