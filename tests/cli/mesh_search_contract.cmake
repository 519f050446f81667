# hexcomb mesh --strategy search: exit 0 with a certified mesh written (JSON:
# hexes, interior vertices, time, nodes), 4 for odd or not 3-connected input
# before any search, 5 on a limit with how far it got, 3 malformed input,
# 2 usage; nothing written to -o unless the command succeeds.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
set(N ${CORPUS}/named)
set(S ${CORPUS}/search)
file(MAKE_DIRECTORY ${WORK})
file(REMOVE ${WORK}/rd.vtk ${WORK}/rd.msh ${WORK}/odd.vtk ${WORK}/not3.vtk ${WORK}/spindle.vtk ${WORK}/bad.vtk)

expect_json(0 certified true mesh ${S}/small_meshes.txt --mesh 2 -o ${WORK}/rd.vtk --strategy search --json --no-geometry)
expect_json(0 hexes 4 mesh ${S}/small_meshes.txt --mesh 2 -o ${WORK}/rd.vtk --strategy search --json --no-geometry)
expect(0 "\"nodes_explored\"" mesh ${S}/small_meshes.txt --mesh 2 -o ${WORK}/rd.msh --strategy search --json --no-geometry)
expect(0 "\"interior_vertices\"" mesh ${S}/small_meshes.txt --mesh 2 -o ${WORK}/rd.msh --strategy search --json --no-geometry)
expect(0 "4 hexes" mesh ${S}/small_meshes.txt --mesh 2 -o ${WORK}/rd.vtk --strategy search --no-geometry)
if(NOT EXISTS ${WORK}/rd.vtk OR NOT EXISTS ${WORK}/rd.msh)
  message(FATAL_ERROR "mesh --strategy search wrote no output")
endif()
# The written mesh passes the independent check with its boundary.
expect(0 "valid: yes" check ${WORK}/rd.vtk --boundary ${S}/rhombic_dodecahedron.txt --boundary-ids vertex)

# No mesh exists: refused before any search.
expect(4 "odd" mesh ${N}/smallest_odd_3conn_F09.txt -o ${WORK}/odd.vtk --strategy search)
expect(4 "not 3-connected" mesh ${N}/smallest_mindeg3_not3conn_F12.txt -o ${WORK}/not3.vtk --strategy search --json)
# A limit: exit 5, saying how far the search got.
expect(5 "time limit 1 s: every budget up to" mesh ${N}/tetragonal_trapezohedron.txt -o ${WORK}/spindle.vtk
       --strategy search --fewest-hexes --time-limit 1)
expect(5 "hex limit 6" mesh ${N}/tetragonal_trapezohedron.txt -o ${WORK}/spindle.vtk --strategy search --fewest-hexes
       --max-hexes 6)
# Malformed input and usage.
expect(3 "open boundary" mesh ${CORPUS}/invalid/open_boundary.txt -o ${WORK}/bad.vtk --strategy search)
expect(2 "unknown strategy" mesh ${N}/cube.txt -o ${WORK}/bad.vtk --strategy shelling)
expect(2 "must be 0 or more, not -3" mesh ${N}/cube.txt -o ${WORK}/bad.vtk --max-hexes -3)
expect(2 "--time-limit: not a finite number: soon" mesh ${N}/cube.txt -o ${WORK}/bad.vtk --time-limit soon)
expect(2 "not a hex mesh format" mesh ${N}/cube.txt -o ${WORK}/bad.obj --strategy search)
foreach(f odd.vtk not3.vtk spindle.vtk bad.vtk)
  if(EXISTS ${WORK}/${f})
    message(FATAL_ERROR "a failed mesh command wrote ${f}")
  endif()
endforeach()

# The benchmark (one JSON object, per quad count) and the database generator.
expect_json(0 sizes.1.solved 2 bench search ${S}/small_meshes.txt --time-limit 5)
expect_json(0 benchmark "search" bench search ${S}/small_meshes.txt --time-limit 5)
expect(0 "17 meshes of 17 boundaries (largest 4 hexes)" generate search-database --max-hexes 4 -o ${WORK}/db.inc)
# The pyramid: 48 hexes by the search, which places 4 and ends on a 44-hex
# mesh the generator grew; given the paper's recipe's 38 hexes as a known
# mesh, that mesh at the first node, named as such.
expect(0 "48 hexes (47 interior vertices) by search (4 hexes placed by the search, 44 from a stored mesh of the grown database)"
       mesh ${CORPUS}/named/schneiders_pyramid.txt -o ${WORK}/pyramid48.vtk --no-geometry)
expect_json(0 source "search and grown database" mesh ${CORPUS}/named/schneiders_pyramid.txt -o ${WORK}/pyramid48.vtk --no-geometry --json)
expect_json(0 stored_hexes 44 mesh ${CORPUS}/named/schneiders_pyramid.txt -o ${WORK}/pyramid48.vtk --no-geometry --json)
expect(0 "1 meshes of 1 boundaries" generate known-meshes ${CORPUS}/arrangement/schneiders_pyramid_recipe_38.vtk -o ${WORK}/known.db)
expect(0 "from the database's known meshes (${WORK}/known.db), no hex searched"
       mesh ${CORPUS}/named/schneiders_pyramid.txt -o ${WORK}/pyramid38.vtk --no-geometry --known-meshes ${WORK}/known.db)
expect_json(0 source "known mesh" mesh ${CORPUS}/named/schneiders_pyramid.txt -o ${WORK}/pyramid38.vtk --no-geometry --json
            --known-meshes ${WORK}/known.db)
expect_json(0 hexes 38 mesh ${CORPUS}/named/schneiders_pyramid.txt -o ${WORK}/pyramid38.vtk --no-geometry --json
            --known-meshes ${WORK}/known.db)
file(WRITE ${WORK}/not_known.db "hexcomb-mesh-database 1 1 1 1\n8 8 1 0 1 2 3 4 5 6 6\n")
expect(3 "not a known-meshes file: mesh database: mesh 1 is not a valid mesh" mesh ${CORPUS}/named/schneiders_pyramid.txt -o ${WORK}/pyramid_bad.vtk --known-meshes ${WORK}/not_known.db)
# The known-meshes file is read with the readers' caps, and is an input the
# output may not overwrite.
expect(3 "/dev/zero:1: binary data in a text file" mesh ${N}/cube.txt -o ${WORK}/cube_k.vtk --known-meshes /dev/zero)
file(COPY_FILE ${WORK}/known.db ${WORK}/known_db.vtk)
expect(2 "is the input file" mesh ${N}/cube.txt -o ${WORK}/known_db.vtk --known-meshes ${WORK}/known_db.vtk)
file(READ ${WORK}/known.db known_before)
file(READ ${WORK}/known_db.vtk known_after)
if(NOT known_before STREQUAL known_after)
  message(FATAL_ERROR "the known-meshes file was overwritten by the output")
endif()
