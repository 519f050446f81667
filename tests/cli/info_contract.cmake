# hexcomb info: one malformed-input case per rule (exit 3, file:line: rule),
# the no-mesh verdicts (exit 4) and usage errors (exit 2).
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
set(I ${CORPUS}/invalid)

expect(3 "not_a_quad.txt:7: not a quad: expected 4 vertex ids, found 3 values" info ${I}/not_a_quad.txt)
expect(3 "index_out_of_range.txt:7: index out of range: quad 5 uses vertex 9, but there are 8 vertices" info ${I}/index_out_of_range.txt)
expect(3 "repeated_vertex.txt:7: repeated vertex in a quad: quad 5 (3 0 4 3) uses vertex 3 twice" info ${I}/repeated_vertex.txt)
expect(3 "duplicated_quad.txt:8: duplicated quad: quad 6 repeats quad 1" info ${I}/duplicated_quad.txt)
expect(3 "non_manifold_edge.txt:8: non-manifold edge: edge (0,1) is in 4 quads (0, 2, 6, 7)" info ${I}/non_manifold_edge.txt)
expect(3 "open_boundary.txt:2: open boundary: edge (0,3) of quad 0 is in no other quad" info ${I}/open_boundary.txt)
expect(3 "inconsistent_orientation.txt:7: inconsistent orientation: quads 0 and 5 both run along edge (0,3) in the same direction" info ${I}/inconsistent_orientation.txt)
expect(3 "non_orientable.txt: non-orientable: the surface contains a Moebius band" info ${I}/non_orientable.txt)
expect(3 "non_manifold_vertex.txt: non-manifold vertex: the quads around vertex 7 form 2 separate fans (pinched vertex)" info ${I}/non_manifold_vertex.txt)
expect(3 "several_components.txt: several components: 2 connected components" info ${I}/several_components.txt)
expect(3 "unused_vertex.txt: unused vertex: vertex 8 is in no quad" info ${I}/unused_vertex.txt)
expect(3 "parse_error.txt:5: expected an integer: vertex id is 'x'" info ${I}/parse_error.txt)
expect(3 "wrong_quad_count.txt:7: wrong quad count" info ${I}/wrong_quad_count.txt)
expect(3 "empty.txt: empty: the file holds no mesh" info ${I}/empty.txt)
expect(3 "cannot open" info ${I}/does_not_exist.txt)
expect(3 "unknown format" info ${CORPUS}/named/README.md)
expect_json(3 error.rule "non-manifold edge" info ${I}/non_manifold_edge.txt --json)

# Valid surfaces without a hex mesh: exit 4 with the reason.
expect(4 "not a sphere (genus 1)" info ${CORPUS}/gmsh/torus_q100.txt)
expect(4 "odd: 9 quads" info ${CORPUS}/named/smallest_odd_3conn_F09.txt)
expect(4 "not 3-connected: vertex 2 has degree 2" info ${CORPUS}/named/k24_beachball.txt)
expect(4 "not 3-connected: quads 1 and 4 share opposite corners 1 and 2" info ${CORPUS}/named/smallest_mindeg3_not3conn_F12.txt)
expect_json(4 hexable false info ${CORPUS}/named/pillow_F2.txt --json)
expect(4 "18 meshes, 0 hexable" info ${CORPUS}/quadrangulations/q3c_F13.txt)

# Hexable surfaces: exit 0, JSON facts.
expect_json(0 hexable true info ${CORPUS}/named/schneiders_pyramid.obj --json)
expect_json(0 three_connected true info ${CORPUS}/named/tetragonal_trapezohedron.txt --json)
expect(0 "58 meshes, 58 hexable" info ${CORPUS}/quadrangulations/q3c_F14.txt)
expect_json(0 name "plantri-q-F12-000003" info ${CORPUS}/quadrangulations/q3c_F12.txt --mesh 2 --json)

# Usage errors: exit 2.
expect(2 "" info)
expect(2 "" frobnicate)
expect(2 "" info ${CORPUS}/named/cube.txt --no-such-option)
