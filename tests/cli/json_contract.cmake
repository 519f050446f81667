# --json on hostile bytes and on every kind of error: bytes that are not
# UTF-8 in a file's contents, its name, a mesh name or the output path come
# out as U+FFFD in JSON that parses; every error is one object of the same
# seven keys (null where a part is absent), usage errors included.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
string(ASCII 255 FF)
string(ASCII 239 191 189 REPLACED)  # U+FFFD in UTF-8

# A byte that is not UTF-8 in the contents and in the name: exit 3, with the
# file, line and rule.
file(WRITE "${WORK}/u8${FF}.txt" "# c V=8 F=6\n1 3 2 ${FF}\n")
expect_error(3 "expected an integer" info "${WORK}/u8${FF}.txt" --json)
expect_json(3 error.file "${WORK}/u8${REPLACED}.txt" info "${WORK}/u8${FF}.txt" --json)
expect_json(3 error.line 2 info "${WORK}/u8${FF}.txt" --json)
expect_json(3 error.where null info "${WORK}/u8${FF}.txt" --json)
expect(3 "u8${FF}.txt:2: expected an integer" info "${WORK}/u8${FF}.txt")

# A mesh name and file names that are not UTF-8 on the success paths: the
# mesh is written and the JSON says so.
file(READ ${CORPUS}/named/cube.txt cube)
string(REPLACE "# cube " "# cube${FF} " cube "${cube}")
file(WRITE "${WORK}/cube${FF}.txt" "${cube}")
expect_json(0 hexable true info "${WORK}/cube${FF}.txt" --json)
expect_json(0 name "cube${REPLACED}" info "${WORK}/cube${FF}.txt" --json)
expect_json(0 hexes 1 mesh "${WORK}/cube${FF}.txt" -o "${WORK}/out${FF}.vtk" --json)
expect_json(0 name "cube${REPLACED}" mesh "${WORK}/cube${FF}.txt" -o "${WORK}/out${FF}.vtk" --json)
expect_json(0 output "${WORK}/out${REPLACED}.vtk" mesh "${WORK}/cube${FF}.txt" -o "${WORK}/out${FF}.vtk" --json)
expect_json(0 valid true check "${WORK}/out${FF}.vtk" --json)
expect_json(0 file "${WORK}/out${REPLACED}.vtk" check "${WORK}/out${FF}.vtk" --json)
expect_json(0 valid true repair "${WORK}/out${FF}.vtk" -o "${WORK}/repaired${FF}.vtk" --json)
# A multi-mesh file streams its meshes; a malformed one is an error object
# of the same shape inside the list.
file(WRITE "${WORK}/two${FF}.txt" "${cube}\n# c${FF} V=8 F=5\n1 3 2 0\n4 6 7 5\n0 4 5 1\n3 7 6 2\n2 6 4 0\n")
expect_json(3 file "${WORK}/two${REPLACED}.txt" info "${WORK}/two${FF}.txt" --json)
expect_json(3 meshes.0.name "cube${REPLACED}" info "${WORK}/two${FF}.txt" --json)
expect_json(3 meshes.1.name "c${REPLACED}" info "${WORK}/two${FF}.txt" --json)
expect_json(3 meshes.1.error.rule "open boundary" info "${WORK}/two${FF}.txt" --json)
expect_json(3 meshes.1.error.line null info "${WORK}/two${FF}.txt" --json)

# Each kind of error, with its exit code and rule, in the one shape.
expect_error(2 "usage" info --json)
expect_error(2 "usage" info ${CORPUS}/named/cube.txt --json --no-such-option)
expect_error(2 "usage" frobnicate --json)
expect_error(2 "usage" mesh ${CORPUS}/named/cube.txt -o ${WORK}/x.obj --json)
expect_json(2 error.file null info --json)
set(BAD ${CORPUS}/volume/malformed_chexa.nas)
expect_error(3 "bad card" check ${BAD} --json)
expect_json(3 error.file ${BAD} check ${BAD} --json)
expect_json(3 error.line 2 check ${BAD} --json)
expect_json(3 error.detail "CHEXA 1 has 7 grid points; hexcomb reads 8-node CHEXA" check ${BAD} --json)
expect_json(3 error.message "${BAD}:2: bad card: CHEXA 1 has 7 grid points; hexcomb reads 8-node CHEXA" check ${BAD} --json)
expect_error(3 "cannot open" check ${WORK}/missing.vtk --json)
expect_json(3 error.line null check ${WORK}/missing.vtk --json)
set(ODD ${CORPUS}/named/smallest_odd_3conn_F09.txt)
expect_error(4 "odd" mesh ${ODD} -o ${WORK}/odd.vtk --json)
expect_error(4 "not 3-connected" mesh ${CORPUS}/named/k24_beachball.txt -o ${WORK}/k24.vtk --json)
expect_error(4 "not a sphere" mesh ${CORPUS}/gmsh/torus_q100.txt -o ${WORK}/torus.vtk --json)
expect_json(4 error.message "smallest_odd_3conn_F09: no hex mesh exists: odd: 9 quads; every hex pairs its faces, so an odd count admits no hex mesh" mesh ${ODD} -o ${WORK}/odd.vtk --json)
expect_error(3 "non-manifold edge" info ${CORPUS}/invalid/non_manifold_edge.txt --json)
expect_error(5 "limit" mesh ${CORPUS}/named/schneiders_pyramid.txt --strategy search --node-limit 1 -o ${WORK}/p.vtk --json)
expect_error(5 "memory limit" mesh ${CORPUS}/named/cube.txt --memory-limit 1 -o ${WORK}/m.vtk --json)
expect_error(6 "cannot write" mesh ${CORPUS}/named/cube.txt -o ${WORK}/no/such/dir/m.vtk --json)
expect_json(6 error.file ${WORK}/no/such/dir/m.vtk mesh ${CORPUS}/named/cube.txt -o ${WORK}/no/such/dir/m.vtk --json)
