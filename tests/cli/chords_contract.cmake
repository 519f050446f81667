# hexcomb chords: the corpus facts in text and JSON, the window picture, and
# the error cases (bad window: exit 2; malformed input: 3; --svg on a torus: 4,
# nothing written).
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
set(N ${CORPUS}/named)
file(MAKE_DIRECTORY ${WORK})

expect(0 "cube: 6 quads, 3 chords" chords ${N}/cube.txt)
expect(0 "chord 0: length 24, 8 self-intersections, needs_decomposition" chords ${N}/schneiders_pyramid.txt)
expect_json(0 chords.0.length 16 chords ${N}/tetragonal_trapezohedron.txt --json)
expect(0 "\"minimum_order\"" chords ${N}/tetragonal_trapezohedron.txt --json --window 3)
expect(0 "\"orientable\": true" chords ${N}/schneiders_pyramid.txt --json)
expect_json(0 window null chords ${CORPUS}/gmsh/torus_q100.txt --json)

file(REMOVE ${WORK}/pyramid.svg)
expect(0 "chords 0 and 1 cross in 8 quads" chords ${N}/schneiders_pyramid.txt --svg ${WORK}/pyramid.svg)
file(READ ${WORK}/pyramid.svg svg)
string(FIND "${svg}" "</svg>" at)
if(at EQUAL -1)
  message(FATAL_ERROR "pyramid.svg is not a complete SVG")
endif()

expect(2 "--window 6: the surface has quads 0..5" chords ${N}/cube.txt --window 6)
expect(3 "open boundary" chords ${CORPUS}/invalid/open_boundary.txt)
file(REMOVE ${WORK}/torus.svg)
expect(4 "needs a sphere" chords ${CORPUS}/gmsh/torus_q100.txt --svg ${WORK}/torus.svg)
if(EXISTS ${WORK}/torus.svg)
  message(FATAL_ERROR "a failed chords --svg left a file behind")
endif()
expect_json(0 bench "chords" bench chords --quads 2000 --repeat 1)
