# Geometry through the command line: mesh --json and check --json report the
# scaled Jacobian, the VTK output carries sheet / quality / strategy cell data
# and boundary point data, render writes SVG and PNG and refuses other
# extensions (exit 2) and unreadable meshes (exit 3) without writing.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
set(N ${CORPUS}/named)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
expect_json(0 quality.positive_fraction 1 mesh ${N}/cube_3x3x3.obj --strategy arrangement -o ${WORK}/grid3.vtk --json)
file(READ ${WORK}/grid3.vtk vtk)
foreach(text "CELL_DATA 27" "SCALARS sheet_i int 1" "SCALARS sheet_j int 1" "SCALARS sheet_k int 1"
             "SCALARS scaled_jacobian" "SCALARS strategy int 1" "POINT_DATA 64" "SCALARS boundary int 1")
  string(FIND "${vtk}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "grid3.vtk lacks '${text}'")
  endif()
endforeach()
# The file with its extra arrays reads back.
expect_json(0 quality.inverted 0 check ${WORK}/grid3.vtk --json)
# A surface without coordinates gets them on the sphere.
expect_json(0 placement.boundary_on_sphere true mesh ${N}/cube_2x2x2.txt --strategy arrangement -o ${WORK}/sphere.msh --json)
expect(0 "27 hexes drawn" render ${WORK}/grid3.vtk -o ${WORK}/grid3.png)
expect_json(0 hexes 27 render ${WORK}/grid3.vtk -o ${WORK}/grid3.svg --view cutaway --color sheet --json)
file(READ ${WORK}/grid3.svg svg)
string(FIND "${svg}" "<polygon" at)
if(at EQUAL -1)
  message(FATAL_ERROR "grid3.svg has no polygon")
endif()
file(READ ${WORK}/grid3.png png HEX LIMIT 8)
if(NOT png STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "grid3.png is not a PNG: ${png}")
endif()
expect(2 "must end in .svg or .png" render ${WORK}/grid3.vtk -o ${WORK}/grid3.jpg)
expect(3 "cannot open" render ${WORK}/missing.vtk -o ${WORK}/missing.png)
foreach(f grid3.jpg missing.png)
  if(EXISTS ${WORK}/${f})
    message(FATAL_ERROR "a failed render wrote ${f}")
  endif()
endforeach()
# The pyramid's default mesh (48 hexes by search) places with no hex inverted
# or degenerate: its minimum scaled Jacobian is above 0.05 (0.148 measured).
expect_json(0 placement.inverted_hexes 0 mesh ${N}/schneiders_pyramid.obj -o ${WORK}/pyramid_placed.vtk --json)
execute_process(COMMAND ${HEXCOMB} check ${WORK}/pyramid_placed.vtk --json OUTPUT_VARIABLE out RESULT_VARIABLE rc)
string(JSON min_sj GET "${out}" quality min_scaled_jacobian)
if(NOT rc EQUAL 0 OR min_sj LESS_EQUAL 0.05)
  message(FATAL_ERROR "the pyramid's default mesh places with min scaled Jacobian ${min_sj} (exit ${rc})")
endif()
# Without time for the optimisation the pyramid's harmonic placement keeps
# inverted hexes: the mesh is written, and the JSON and a warning say so.
expect_json(0 placement.placed_well false mesh ${N}/schneiders_pyramid.obj -o ${WORK}/pyramid_rushed.vtk
            --placement-time-limit 0 --json)
expect(0 "warning: schneiders_pyramid: the placement leaves" mesh ${N}/schneiders_pyramid.obj
       -o ${WORK}/pyramid_rushed.vtk --placement-time-limit 0)
expect_json(0 placement.placed_well true mesh ${N}/schneiders_pyramid.obj -o ${WORK}/pyramid_placed.vtk --json)
# The 12^3 grid's boundary, meshed as the exact grid (1,728 hexes), places
# back on the grid: no hex below 0.99 (before placement at this size: 1,720
# inverted, every interior vertex at the centroid).
expect(0 "" generate grid 12 --surface ${WORK}/grid12.obj)
execute_process(COMMAND ${HEXCOMB} mesh ${WORK}/grid12.obj -o ${WORK}/grid12.vtk --json OUTPUT_VARIABLE out RESULT_VARIABLE rc)
string(JSON grid_hexes GET "${out}" hexes)
string(JSON grid_min GET "${out}" placement min_scaled_jacobian)
string(JSON grid_well GET "${out}" placement placed_well)
if(NOT rc EQUAL 0 OR NOT grid_hexes EQUAL 1728 OR grid_min LESS_EQUAL 0.99 OR NOT grid_well)
  message(FATAL_ERROR "the 12^3 grid boundary meshes as ${grid_hexes} hexes placed with min scaled Jacobian ${grid_min} (exit ${rc})")
endif()
