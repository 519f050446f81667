# hexcomb repair: the paper's Table 1 mesh is pillowed to a certified mesh with
# the same 16 boundary quads (exit 0, output written); a malformed hex or a
# non-3-connected boundary cannot be repaired (exit 1 / 4, nothing written);
# malformed files exit 3, usage errors 2.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
set(A ${CORPUS}/arrangement)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

expect(0 "20 hexes -> 74 hexes after 3 pillows, certified, 16 boundary quads"
       repair ${A}/suzuki2005_table1_20hex.nas --boundary ${A}/suzuki2005_table1_boundary.txt -o ${WORK}/table1.nas)
if(NOT EXISTS ${WORK}/table1.nas)
  message(FATAL_ERROR "repair reported success but wrote nothing")
endif()
# The written mesh reads back and is already valid: no pillow needed.
expect(0 "74 hexes -> 74 hexes after 0 pillows"
       repair ${WORK}/table1.nas --boundary ${A}/suzuki2005_table1_boundary.txt -o ${WORK}/again.vtk)
expect_json(0 boundary_quads 16 repair ${A}/suzuki2005_table1_20hex.nas -o ${WORK}/table1.vtk --json)
expect_json(0 violations_before 34 repair ${A}/suzuki2005_table1_20hex.nas -o ${WORK}/table1.msh --json)

expect(1 "a malformed hex cannot be repaired" repair ${A}/repeated_node.nas -o ${WORK}/malformed.vtk)
expect(4 "no valid hex mesh has this boundary: not 3-connected: vertex 5 has degree 2"
       repair ${A}/doublet_two_faces.nas -o ${WORK}/doublet.vtk)
expect_json(4 status "no_boundary_mesh" repair ${A}/doublet_two_faces.nas -o ${WORK}/doublet.vtk --json)
expect(3 "CHEXA 1 has 7 grid points" repair ${A}/chexa_seven_nodes.nas -o ${WORK}/seven.vtk)
expect(3 "unknown node" repair ${A}/suzuki2005_table1_20hex.nas --boundary ${A}/schneiders_pyramid.txt -o ${WORK}/x.vtk)
foreach(f malformed.vtk doublet.vtk seven.vtk x.vtk)
  if(EXISTS ${WORK}/${f})
    message(FATAL_ERROR "a failed repair wrote ${f}")
  endif()
endforeach()

expect(2 "not a hex mesh format" repair ${A}/suzuki2005_table1_20hex.nas -o ${WORK}/out.txt)
expect(2 "" repair ${A}/suzuki2005_table1_20hex.nas)
