# hexcomb mesh --strategy arrangement: certified meshes for what it handles
# (exit 0), exit 5 with the reason for what it does not (a surface no order
# of chord collapses reduces to the cube), nothing written then.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
set(N ${CORPUS}/named)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
expect(0 "8 hexes" mesh ${N}/cube_2x2x2.txt --strategy arrangement --no-geometry -o ${WORK}/grid.vtk)
expect(0 "by arrangement, certified" mesh ${N}/cube_3x3x3.txt --strategy arrangement --no-geometry -o ${WORK}/grid3.vtk)
# --json lists the surfaces as inserted: the grid's six slices are peeled layers; the
# sweep input has one surface inserted as a cut through its self-crossing chord.
expect_json(0 surfaces.0.kind "peel" mesh ${N}/cube_3x3x3.txt --strategy arrangement --no-geometry --json -o ${WORK}/grid3j.vtk)
expect_json(0 surfaces.3.chord_self_intersections 2 mesh ${CORPUS}/arrangement/sweep_3x3x2.txt --strategy arrangement --no-geometry --json -o ${WORK}/sweep.vtk)
# Schneiders' pyramid: no order of collapses reaches the cube (its 24-chord
# alone is left), so the 24-chord's surface gets a self-intersection column
# between two base points of identical type (composition by base points).
expect(0 "\"kind\": \"column\"" mesh ${N}/schneiders_pyramid.txt --strategy arrangement --no-geometry --json -o ${WORK}/pyramid.vtk)
expect(5 "no chord of a 8-quad surface collapses" mesh ${N}/schneiders_pyramid.txt --strategy arrangement --no-composition -o ${WORK}/pyramid_no.vtk)
if(EXISTS ${WORK}/pyramid_no.vtk)
  message(FATAL_ERROR "a failed arrangement wrote its output")
endif()
# --arrangement-time-limit bounds composition too: with almost no time the
# pyramid is not composed, and the reason says why.
expect(5 "time limit" mesh ${N}/schneiders_pyramid.txt --strategy arrangement --arrangement-time-limit 0.001 -o ${WORK}/pyramid_t.vtk)
if(EXISTS ${WORK}/pyramid_t.vtk)
  message(FATAL_ERROR "a timed-out arrangement wrote its output")
endif()
expect(2 "" mesh ${N}/schneiders_pyramid.txt --strategy arrangement --column-search -1 -o ${WORK}/pyramid_u.vtk)
# A limit too large for a double is refused like any limit that is not a
# finite number (it once aborted the CLI, then meant no limit).
expect(2 "--arrangement-time-limit: not a finite number: 1e999" mesh ${N}/schneiders_pyramid.txt --strategy arrangement --arrangement-time-limit 1e999 --no-geometry -o ${WORK}/pyramid_inf.vtk)
# The pyramid by the paper's method: composed by base points of identical type.
expect_json(0 hexes 82 mesh ${N}/schneiders_pyramid.txt --strategy arrangement --no-geometry --json -o ${WORK}/pyramid_a.vtk)
# hexcomb bench search --strategy arrangement: the same figures for the
# arrangement strategy, with how many meshes came from composition.
expect_json(0 sizes.0.by_composition 1 bench search --strategy arrangement ${N}/schneiders_pyramid.txt)
expect_json(0 benchmark "arrangement" bench search --strategy arrangement ${N}/cube_2x2x2.txt)
expect(2 "" bench search --strategy sideways ${N}/cube.txt)
