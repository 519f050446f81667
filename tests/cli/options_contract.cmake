# Numeric options: finite and in range, or exit 2 with a plain message;
# --memory-limit is a real limit (exit 5, rule "memory limit").
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(CUBE ${CORPUS}/named/cube.txt)
set(PYRAMID ${CORPUS}/named/schneiders_pyramid.txt)
expect(0 "certified" generate grid 1 -o ${WORK}/g1.vtk)

expect(2 "--time-limit: not a finite number: nan" mesh ${PYRAMID} --strategy search --time-limit nan -o ${WORK}/m.vtk)
expect(2 "--time-limit: not a finite number: inf" mesh ${PYRAMID} --strategy search --time-limit inf -o ${WORK}/m.vtk)
expect(2 "--improve: must be 0 or more, not -1" mesh ${CUBE} --improve -1 -o ${WORK}/m.vtk)
expect(2 "--time-limit: must be 0 or more, not -5" repair ${WORK}/g1.vtk --time-limit -5 -o ${WORK}/r.vtk)
expect(2 "--max-pillows: must be 0 or more, not -1" repair ${WORK}/g1.vtk --max-pillows -1 -o ${WORK}/r.vtk)
expect(2 "--mesh: must be 0 or more, not -1" mesh ${CUBE} --mesh -1 -o ${WORK}/m.vtk)
expect(2 "--mesh: must be 0 or more, not -1" info ${CUBE} --mesh -1)
expect(2 "--window: must be 0 or more, not -1" chords ${CUBE} --window -1)
expect(2 "--max-violations: not a finite number: nan" check ${WORK}/g1.vtk --max-violations nan)
expect(2 "--seed: must be 0 or more, not -1" generate random --quads 12 --seed -1)
expect(2 "--azimuth: not a finite number: nan" render ${WORK}/g1.vtk -o ${WORK}/r.svg --azimuth nan)
expect(2 "--elevation: not a finite number: nan" render ${WORK}/g1.vtk -o ${WORK}/r.svg --elevation nan)
expect(2 "--sheets: must be 0 or more, not -2" render ${WORK}/g1.vtk -o ${WORK}/r.svg --color sheet --sheets 0,-2)
expect(2 "--memory-limit: Value 0 not in range 1 to 1073741824" mesh ${CUBE} --memory-limit 0 -o ${WORK}/m.vtk)
expect(2 "--memory-limit: not a finite number: nan" mesh ${CUBE} --memory-limit nan -o ${WORK}/m.vtk)

# The memory limit holds: 1 MiB is too little to read the database, 512 MiB
# enough for the cube.
expect(5 "out of memory" mesh ${CUBE} --memory-limit 1 -o ${WORK}/m.vtk)
expect_json(5 error.rule "memory limit" mesh ${CUBE} --memory-limit 1 -o ${WORK}/m.vtk --json)
expect_json(0 hexes 1 mesh ${CUBE} --memory-limit 512 -o ${WORK}/m.vtk --json)
# Whatever the limit, the program ends by exit 0 or exit 5, never by a signal
# (a bad_alloc where it cannot be thrown would abort).
foreach(mib 2 4 8 16 32 64 128)
  execute_process(COMMAND ${HEXCOMB} mesh ${CORPUS}/named/schneiders_pyramid.txt --strategy search --no-geometry
                          --memory-limit ${mib} -o ${WORK}/m_${mib}.vtk RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc MATCHES "^[05]$")
    message(FATAL_ERROR "mesh --memory-limit ${mib}: exit ${rc}, expected 0 or 5")
  endif()
endforeach()
