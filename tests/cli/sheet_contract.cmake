# hexcomb sheet insert / collapse: a sheet inserted along the interface of a
# set of hexes (the three mid-planes of the 2x2x2 grid: its parity classes
# give the 3x3x3 grid) and one collapsed again (exit 0, written); a set whose
# interface is no immersed surface (exit 1), an unknown sheet or a non-hex
# output (exit 2), a malformed hex list (exit 3), nothing written then.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

expect(0 "8 hexes" generate grid 2 -o ${WORK}/g2.vtk)
file(WRITE ${WORK}/parity.txt "# hexes whose cell (i, j, k) has an odd i + j + k\n1 2 4 7\n")
expect(0 "8 hexes -> 27 (+12 along it, +6 in self-intersection columns, +1 at triple points), certified"
       sheet insert ${WORK}/g2.vtk --hexes ${WORK}/parity.txt -o ${WORK}/g3.vtk)
expect(0 "valid: yes" check ${WORK}/g3.vtk)
expect_json(0 triple_hexes 1 sheet insert ${WORK}/g2.vtk --hexes ${WORK}/parity.txt -o ${WORK}/g3.msh --json)
expect(0 "sheet 0 collapsed, 27 hexes -> 18, certified" sheet collapse ${WORK}/g3.vtk --sheet 0 -o ${WORK}/g32.vtk)
# Along the boundary: one hex's faces all become a sheet, a pillow around it.
file(WRITE ${WORK}/one.txt "0\n")
expect(0 "8 hexes -> 14 (+6 along it" sheet insert ${WORK}/g2.vtk --hexes ${WORK}/one.txt --along-boundary -o ${WORK}/p.vtk)

# Two diagonal hexes of the bottom layer: their crossing stops inside, at
# the centre vertex (26: generate grid numbers the 26 boundary vertices first).
file(WRITE ${WORK}/half.txt "0 3\n")
expect(1 "not an immersion at vertex 26" sheet insert ${WORK}/g2.vtk --hexes ${WORK}/half.txt -o ${WORK}/bad.vtk)
expect(2 "has 9 sheets" sheet collapse ${WORK}/g3.vtk --sheet 9 -o ${WORK}/bad2.vtk)
expect(2 "not a hex mesh format" sheet insert ${WORK}/g2.vtk --hexes ${WORK}/parity.txt -o ${WORK}/bad3.obj)
file(WRITE ${WORK}/junk.txt "1 2\nx\n")
expect(3 "junk.txt:2" sheet insert ${WORK}/g2.vtk --hexes ${WORK}/junk.txt -o ${WORK}/bad4.vtk)
file(WRITE ${WORK}/far.txt "8\n")
expect(3 "hex 8 is not in the mesh (8 hexes)" sheet insert ${WORK}/g2.vtk --hexes ${WORK}/far.txt -o ${WORK}/bad5.vtk)
foreach(f bad.vtk bad2.vtk bad3.obj bad4.vtk bad5.vtk)
  if(EXISTS ${WORK}/${f})
    message(FATAL_ERROR "a failed sheet edit wrote ${f}")
  endif()
endforeach()

# The corpus's counterexample to the paper's claim, rebuilt from the 4x4x4 grid.
expect(0 "64 hexes" generate grid 4 -o ${WORK}/g4.vtk)
expect(0 "64 hexes -> 130" sheet insert ${WORK}/g4.vtk --hexes ${CORPUS}/arrangement/klein_cut_grid4.txt -o ${WORK}/klein.vtk)
expect(0 "1 sheets in scope, 1 counterexamples" check ${WORK}/klein.vtk)
expect_json(0 sheet_claim.in_scope.0.identical_iff_odd_euler_plus_triple_points true check ${WORK}/klein.vtk --json)

# Spanning surfaces of a one-chord sphere (the 8-quad plantri sphere, which
# is the pyramid with its 8-chord collapsed): with 2 triple points every
# such surface needs a curve without triple point, so none with 0 of them.
set(F08 ${CORPUS}/quadrangulations/q3c_F08.txt)
expect(0 "0 surfaces spanning its chord with 2 triple points and 0 bare curves" sheet spanning ${F08} --bare-curves 0)
expect(0 "\"gluings_tried\"" sheet spanning ${F08} --bare-curves 0 --json)
expect(1 "3 chords" sheet spanning ${CORPUS}/named/cube.txt)
expect(1 "cannot hold 1 triple points and 0 bare curves" sheet spanning ${F08} --triple-points 1 --bare-curves 0)
expect(2 "" sheet spanning ${F08} --triple-points 3)

# hexcomb sheet columns: the recipe's 38-hex pyramid mesh.  Its 24-chord's
# sheet meets itself along 4 columns: two pass a triple point (a hex twice),
# one runs along the boundary, one collapses; taken out and put back, the
# same mesh (exit 0).  Table 1's four all pass a triple point or run along
# the boundary.
expect(0 "columns taken out one after another: 1, leaving 34 hexes and 3 columns; put back: the same mesh"
       sheet columns ${CORPUS}/arrangement/schneiders_pyramid_recipe_38.vtk)
expect(0 "the column passes hex 0 twice" sheet columns ${CORPUS}/arrangement/schneiders_pyramid_recipe_38.vtk)
expect_json(0 decomposition.columns_taken_out 0 sheet columns ${CORPUS}/arrangement/suzuki2005_table1_20hex.nas --json)
expect(3 "" sheet columns ${WORK}/junk.txt)
