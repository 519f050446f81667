# The readers on hostile input: every refusal is exit 3 with the file, the
# line when there is one, and the rule; nothing hangs on an endless stream.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
set(I ${CORPUS}/invalid)
set(IO ${CORPUS}/io)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# NASTRAN large field: GRID* continued after *G1, '*' and blank markers (and
# CHEXA* over three lines) is a valid 1-hex box; it was refused.
expect(0 "valid: yes" check ${IO}/box_large_field.nas)

# Mixed meshes are no hex meshes, in MEDIT and NASTRAN as in VTK and MSH;
# faces, edges and shell elements beside the hexes are skipped as there.
expect(3 "${I}/tetrahedra_in_hex_mesh.mesh:21: not a hex: 1 Tetrahedra; hex meshes hold Hexahedra only" check ${I}/tetrahedra_in_hex_mesh.mesh)
expect(3 "${I}/chexcz_in_hex_mesh.nas:19: not a hex: CHEXCZ element; hex meshes need CHEXA" check ${I}/chexcz_in_hex_mesh.nas)
expect(0 "valid: yes" check ${IO}/grid211_boundary_faces.mesh)
expect(0 "valid: yes" check ${IO}/grid211_shells.nas)

# NaN and infinite coordinates, text and binary, surfaces and hex meshes.
expect(3 "${I}/nan_coordinate.obj:4: non-finite coordinate: y is 'nan'" info ${I}/nan_coordinate.obj)
expect(3 "${I}/overflow_coordinate.obj:4: non-finite coordinate: z is '1e999', beyond the range of a double" info ${I}/overflow_coordinate.obj)
expect(3 "${I}/inf_coordinate.off:10: non-finite coordinate" info ${I}/inf_coordinate.off)
expect(3 "${I}/nan_coordinate.vtk:6: non-finite coordinate" info ${I}/nan_coordinate.vtk)
expect(3 "${I}/nan_coordinate_binary.vtk:5: non-finite coordinate: point coordinates is nan" info ${I}/nan_coordinate_binary.vtk)
expect(3 "${I}/inf_coordinate.msh:7: non-finite coordinate" info ${I}/inf_coordinate.msh)
expect(3 "${I}/nan_coordinate.mesh:16: non-finite coordinate" check ${I}/nan_coordinate.mesh)
expect(3 "${I}/inf_coordinate.nas:7: non-finite coordinate: X3 of GRID is '-Infinity'" check ${I}/inf_coordinate.nas)
expect(3 "non-finite coordinate" mesh ${I}/nan_coordinate.obj -o ${WORK}/nan.vtk)
if(EXISTS ${WORK}/nan.vtk)
  message(FATAL_ERROR "a refused input wrote its output")
endif()

# Endless and special inputs: /dev/zero is binary data at once, a directory
# says it is one.
file(CREATE_LINK /dev/zero ${WORK}/zero.obj SYMBOLIC)
file(CREATE_LINK /dev/zero ${WORK}/zero.mesh SYMBOLIC)
expect(3 "${WORK}/zero.obj:1: binary data in a text file: a NUL byte at column 1" info ${WORK}/zero.obj)
expect(3 "${WORK}/zero.mesh:1: binary data in a text file" check ${WORK}/zero.mesh)
file(MAKE_DIRECTORY ${WORK}/folder.obj ${WORK}/folder.vtk)
expect(3 "${WORK}/folder.obj: is a directory: expected a mesh file" info ${WORK}/folder.obj)
expect(3 "${WORK}/folder.vtk: is a directory" check ${WORK}/folder.vtk)

# A UTF-8 byte order mark is skipped in every text format.
foreach(f bom_cube.txt bom_cube.obj bom_cube.off bom_cube.vtk bom_cube.msh)
  expect(0 "hexable: yes" info ${IO}/${f})
endforeach()
foreach(f bom_grid211.mesh bom_grid211.nas)
  expect(0 "valid: yes" check ${IO}/${f})
endforeach()

# Cells of dimension 0 to 2 beside the hexes are left out, and check says how many.
expect(0 "skipped: 4 cells of dimension 0 to 2 in the file" check ${CORPUS}/io/grid211_shells.nas)
expect_json(0 skipped_cells 4 check ${CORPUS}/io/grid211_boundary_faces.mesh --json)
expect_json(0 skipped_cells 0 check ${CORPUS}/io/bom_grid211.nas --json)
