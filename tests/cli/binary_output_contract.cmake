# Binary hex mesh output: .vtu by its extension, .vtk and .msh binary through
# --binary on every command that writes a hex mesh (mesh, repair, sheet
# insert / collapse, generate grid); each file reads back through check.  A
# binary variant the writers do not have is a usage error (exit 2) before any
# work; a malformed binary file is an input error (exit 3) naming the rule.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(CUBE ${CORPUS}/named/cube_3x3x3.txt)

expect(0 "written to ${WORK}/c.vtu" mesh ${CUBE} -o ${WORK}/c.vtu)
expect(0 "c.vtu: 27 hexes, 64 vertices, 54 boundary quads" check ${WORK}/c.vtu)
expect(0 "valid: yes" check ${WORK}/c.vtu --boundary ${CUBE})
expect_json(0 format "vtu" check ${WORK}/c.vtu --json)
expect_json(0 valid true check ${WORK}/c.vtu --json)
expect(0 "written to ${WORK}/c.vtk" mesh ${CUBE} --binary -o ${WORK}/c.vtk)
file(READ ${WORK}/c.vtk head LIMIT 60)
if(NOT head MATCHES "\nBINARY\n")
  message(FATAL_ERROR "mesh --binary -o c.vtk wrote no VTK BINARY file: ${head}")
endif()
expect(0 "valid: yes" check ${WORK}/c.vtk)
expect(0 "written to ${WORK}/c.msh" mesh ${CUBE} --binary -o ${WORK}/c.msh)
file(READ ${WORK}/c.msh head LIMIT 20)
if(NOT head STREQUAL "$MeshFormat\n4.1 1 8\n")
  message(FATAL_ERROR "mesh --binary -o c.msh wrote no binary MSH 4.1: ${head}")
endif()
expect(0 "valid: yes" check ${WORK}/c.msh)
expect_json(0 hexes 27 mesh ${CUBE} -o ${WORK}/j.vtu --json)

# The other writing commands take the same option.
expect(0 "8 hexes" generate grid 2 --binary -o ${WORK}/g2.msh)
file(WRITE ${WORK}/parity.txt "1 2 4 7\n")
expect(0 "8 hexes -> 27" sheet insert ${WORK}/g2.msh --hexes ${WORK}/parity.txt --binary -o ${WORK}/g3.vtk)
expect(0 "sheet 0 collapsed, 27 hexes -> 18" sheet collapse ${WORK}/g3.vtk --sheet 0 -o ${WORK}/g32.vtu)
expect(0 "g32.vtu: 18 hexes, 48 vertices, 42 boundary quads" check ${WORK}/g32.vtu)
expect(0 "20 hexes -> 74 hexes after 3 pillows, certified" repair ${CORPUS}/arrangement/suzuki2005_table1_20hex.nas
       --boundary ${CORPUS}/arrangement/suzuki2005_table1_boundary.txt --binary -o ${WORK}/r.msh)
expect(0 "r.msh: 74 hexes" check ${WORK}/r.msh)
expect(0 "valid: yes" check ${WORK}/r.msh)

# No binary NASTRAN, MEDIT or MSH 2.2: refused before the input is read.
expect(2 "NASTRAN is written as text only" mesh ${WORK}/missing.txt --binary -o ${WORK}/x.nas)
expect(2 "MEDIT is written as text only" repair ${WORK}/missing.vtk --binary -o ${WORK}/x.mesh)
expect(2 "binary MSH is written as version 4.1" generate grid 2 --binary --msh-version 2.2 -o ${WORK}/x.msh)
expect(2 "not a hex mesh format" mesh ${CUBE} -o ${WORK}/x.vtu.gz)
file(GLOB left ${WORK}/x.*)
if(left)
  message(FATAL_ERROR "refused outputs were written: ${left}")
endif()

# A VTU cut where its appended data begins, a compressed one and a binary
# MSH with the wrong endianness int: exit 3 with the file and the rule.
file(READ ${WORK}/c.vtu text LIMIT 4096)
string(FIND "${text}" "encoding=\"raw\">" at)
math(EXPR at "${at} + 22")  # past the tag, its newline and indent, and the '_'
string(SUBSTRING "${text}" 0 ${at} cut)
file(WRITE ${WORK}/cut.vtu "${cut}")
# The points come after the fields: their offset is past the end.
expect(3 "is past the end of the appended data (2 bytes)" check ${WORK}/cut.vtu)
expect_error(3 "bad offset" check ${WORK}/cut.vtu --json)
expect_error(3 "unsupported" check ${CORPUS}/io/cube27_vtk9_zlib.vtu --json)
expect(3 "cube27_vtk9_zlib.vtu:2: unsupported: compressed data (vtkZLibDataCompressor)" check ${CORPUS}/io/cube27_vtk9_zlib.vtu)
file(WRITE ${WORK}/endian.msh "$MeshFormat\n4.1 1 8\nabcd\n$EndMeshFormat\n")
expect(3 "bad header: the endianness int is" check ${WORK}/endian.msh)
