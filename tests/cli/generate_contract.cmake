# hexcomb generate random / named: sizes and classes as requested (checked
# with hexcomb info), reproducible from the seed, atomic output, usage errors.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
file(MAKE_DIRECTORY ${WORK})

expect_json(0 surfaces.0.quads 40 generate random --quads 40 --seed 3 -o ${WORK}/r40.txt --json)
expect(0 "3-connected, even quads" info ${WORK}/r40.txt)
expect_json(0 hexable true info ${WORK}/r40.txt --json)
expect(0 "" generate random --quads 40 --seed 3 -o ${WORK}/r40_again.txt)
file(READ ${WORK}/r40.txt first)
file(READ ${WORK}/r40_again.txt second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "the same seed gave two different surfaces")
endif()

expect(0 "" generate random --quads 41 --seed 1 --odd -o ${WORK}/odd.txt)
expect(4 "odd" info ${WORK}/odd.txt)
expect(0 "" generate random --quads 30 --seed 2 --not-3-connected -o ${WORK}/n3c.obj)
expect(4 "not 3-connected" info ${WORK}/n3c.obj)
expect_json(4 has_points true info ${WORK}/n3c.obj --json)
expect(0 "nearest achievable" generate random --quads 7 --seed 1 -o ${WORK}/r8.txt)
expect(0 "F=8" generate random --quads 8 --seed 5)
expect(0 "" generate random --quads 20 --seed 10 --count 5 -o ${WORK}/five.txt)
expect(0 "5 meshes, 5 hexable" info ${WORK}/five.txt)
expect(2 "several surfaces need the .txt format" generate random --quads 20 --count 2 -o ${WORK}/two.obj)

foreach(name cube cube_2x2x2 schneiders_pyramid tetragonal_trapezohedron)
  expect_json(0 surfaces.0.name "${name}" generate named ${name} -o ${WORK}/${name}.obj --json)
  expect(0 "hexable: yes" info ${WORK}/${name}.obj)
endforeach()
expect(0 "16 quads" info ${WORK}/schneiders_pyramid.obj)
file(REMOVE ${WORK}/unknown.txt)
expect(2 "unknown surface 'dodecahedron'" generate named dodecahedron -o ${WORK}/unknown.txt)
if(EXISTS ${WORK}/unknown.txt)
  message(FATAL_ERROR "a failed generate named left a file behind")
endif()
expect(2 "--quads" generate random --seed 1)

# A known-meshes file for `mesh --known-meshes`: certified meshes only.
file(REMOVE ${WORK}/known.db ${WORK}/known_bad.db)
expect(0 "1 meshes of 1 boundaries" generate known-meshes ${CORPUS}/arrangement/schneiders_pyramid_recipe_38.vtk
       -o ${WORK}/known.db)
file(STRINGS ${WORK}/known.db header LIMIT_COUNT 1)
if(NOT header STREQUAL "hexcomb-mesh-database 1 38 4 1")
  message(FATAL_ERROR "generate known-meshes wrote '${header}', not one 38-hex mesh")
endif()
expect(1 "not a valid mesh" generate known-meshes ${CORPUS}/arrangement/suzuki2005_table1_20hex.nas -o ${WORK}/known_bad.db)
if(EXISTS ${WORK}/known_bad.db)
  message(FATAL_ERROR "a failed generate known-meshes left a file behind")
endif()

# The grid's boundary surface is a valid surface on the mesh's vertex ids
# (boundary vertices first): it meshes, and it is the mesh's boundary.
expect(0 "certified" generate grid 3 -o ${WORK}/grid3.vtk --surface ${WORK}/grid3.txt)
expect(0 "27 hexes" mesh ${WORK}/grid3.txt -o ${WORK}/grid3_again.vtk --no-geometry)
expect(0 "valid: yes" check ${WORK}/grid3.vtk --boundary ${WORK}/grid3.txt)
