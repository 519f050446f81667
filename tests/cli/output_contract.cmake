# Output safety: -o is checked before any work (format, directory, an
# existing file this user may not replace, the input itself), a failure
# leaves no output and no temporary file and an existing output untouched, a
# symbolic link is written through, and output failures exit 6.
include(${CMAKE_CURRENT_LIST_DIR}/expect.inc)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(CUBE ${CORPUS}/named/cube.txt)
set(ODD ${CORPUS}/named/smallest_odd_3conn_F09.txt)

# No temporary file is left in the work directory.
function(expect_no_temporary)
  file(GLOB left ${WORK}/*.tmp* ${WORK}/*.probe*)
  if(left)
    message(FATAL_ERROR "temporary files left: ${left}")
  endif()
endfunction()
function(expect_content path text)
  file(READ ${path} content)
  if(NOT content STREQUAL text)
    message(FATAL_ERROR "${path} changed: '${content}'")
  endif()
endfunction()

# The output is checked before the input is read: a missing input is not
# what the error is about.
expect(2 "not a hex mesh format" mesh ${WORK}/missing.txt -o ${WORK}/m.vtk.gz)
expect(6 "m.vtk: cannot write: directory ${WORK}/no: No such file or directory" mesh ${WORK}/missing.txt -o ${WORK}/no/m.vtk)
file(WRITE ${WORK}/plain "x")
expect(6 "${WORK}/plain is not a directory" mesh ${WORK}/missing.txt -o ${WORK}/plain/m.vtk)
file(CREATE_LINK /dev/null ${WORK}/null.vtk SYMBOLIC)
expect(6 "null.vtk: cannot write: it exists and is not a regular file; not replaced" mesh ${WORK}/missing.txt -o ${WORK}/null.vtk)
expect(2 "not a surface format" generate grid 2 -o ${WORK}/g.vtk --surface ${WORK}/g.stl)
expect(6 "cannot write" generate grid 2 -o ${WORK}/no/g.vtk)
expect(6 "cannot write" render ${WORK}/missing.vtk -o ${WORK}/no/r.svg)
expect(6 "cannot write" chords ${CUBE} --svg ${WORK}/no/c.svg)
expect(6 "cannot write" generate random --quads 12 -o ${WORK}/no/r.txt)
expect_no_temporary()

# A read-only existing output is not replaced (also for root, who may write
# anything: the mode bits decide).
file(WRITE ${WORK}/ro.vtk "keep")
file(CHMOD ${WORK}/ro.vtk PERMISSIONS OWNER_READ GROUP_READ WORLD_READ)
expect(6 "ro.vtk: cannot write: the existing file is read-only; not replaced" mesh ${CUBE} -o ${WORK}/ro.vtk)
expect_content(${WORK}/ro.vtk "keep")
# Another user's file this one may not write: only root can make one here.
file(WRITE ${WORK}/foreign.vtk "keep")
execute_process(COMMAND chown 65534 ${WORK}/foreign.vtk RESULT_VARIABLE chown_rc ERROR_QUIET)
if(chown_rc EQUAL 0)
  expect(6 "belongs to another user and is not writable by this one; not replaced" mesh ${CUBE} -o ${WORK}/foreign.vtk)
  expect_content(${WORK}/foreign.vtk "keep")
endif()
# A file this user may write is replaced and keeps its mode bits.
file(WRITE ${WORK}/mine.vtk "old")
file(CHMOD ${WORK}/mine.vtk PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ)
expect(0 "written to ${WORK}/mine.vtk" mesh ${CUBE} -o ${WORK}/mine.vtk)
execute_process(COMMAND stat -c %a ${WORK}/mine.vtk OUTPUT_VARIABLE mode OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT mode STREQUAL "640")
  message(FATAL_ERROR "the replaced file has mode ${mode}, not 640")
endif()

# A symbolic link stays a link and its target gets the mesh, also when the
# link dangles.
file(WRITE ${WORK}/target.vtk "old")
file(CREATE_LINK target.vtk ${WORK}/link.vtk SYMBOLIC)
expect(0 "1 hexes" mesh ${CUBE} -o ${WORK}/link.vtk)
if(NOT IS_SYMLINK ${WORK}/link.vtk)
  message(FATAL_ERROR "link.vtk was replaced by a regular file")
endif()
expect_json(0 hexes 1 check ${WORK}/target.vtk --json)
file(CREATE_LINK new_target.vtk ${WORK}/dangling.vtk SYMBOLIC)
expect(0 "1 hexes" mesh ${CUBE} -o ${WORK}/dangling.vtk)
expect_json(0 hexes 1 check ${WORK}/new_target.vtk --json)
if(NOT IS_SYMLINK ${WORK}/dangling.vtk)
  message(FATAL_ERROR "dangling.vtk was replaced by a regular file")
endif()

# -o the input itself, by name, by a symbolic link or by a hard link: a
# usage error before any work, the input untouched.
file(COPY_FILE ${WORK}/target.vtk ${WORK}/in.vtk)
file(READ ${WORK}/in.vtk input)
expect(2 "${WORK}/in.vtk: is the input file ${WORK}/in.vtk" repair ${WORK}/in.vtk -o ${WORK}/in.vtk)
file(CREATE_LINK in.vtk ${WORK}/in_link.vtk SYMBOLIC)
expect(2 "is the input file" repair ${WORK}/in.vtk -o ${WORK}/in_link.vtk)
file(CREATE_LINK ${WORK}/in.vtk ${WORK}/in_hard.vtk)
expect(2 "is the input file" sheet collapse ${WORK}/in.vtk --sheet 0 -o ${WORK}/in_hard.vtk)
file(COPY_FILE ${CUBE} ${WORK}/cube.txt)
file(CREATE_LINK ${WORK}/cube.txt ${WORK}/cube_hard.vtk)
expect(2 "is the input file" mesh ${WORK}/cube.txt -o ${WORK}/cube_hard.vtk)
expect_content(${WORK}/in.vtk "${input}")
file(READ ${CUBE} cube)
expect_content(${WORK}/cube.txt "${cube}")

# Atomic output: a command that fails writes nothing, leaves no temporary
# file and an existing output as it was.
expect(4 "odd" mesh ${ODD} -o ${WORK}/failed.vtk)
if(EXISTS ${WORK}/failed.vtk)
  message(FATAL_ERROR "a failed mesh command wrote its output")
endif()
file(WRITE ${WORK}/existing.vtk "keep")
expect(4 "odd" mesh ${ODD} -o ${WORK}/existing.vtk)
expect(4 "cannot repair" repair ${CORPUS}/volume/broken_glued_twice.nas -o ${WORK}/existing.vtk)
expect_content(${WORK}/existing.vtk "keep")
expect_no_temporary()

# A signal while the output is written removes the temporary file: the
# command is stopped as soon as its temporary file appears.
set(BIG ${WORK}/big.vtk)
execute_process(
  COMMAND sh -c "\"$0\" generate grid 60 -o \"$1\" & p=$!
                 while kill -0 $p 2>/dev/null; do
                   for f in \"$1\".tmp*; do [ -e \"$f\" ] && kill -TERM $p && break 2; done
                 done
                 wait $p; echo \"rc=$?\"" ${HEXCOMB} ${BIG}
  OUTPUT_VARIABLE signalled ERROR_VARIABLE ignored)
if(NOT signalled MATCHES "rc=143")
  message(FATAL_ERROR "the write was not stopped by SIGTERM (${signalled}); the test needs a slower write")
endif()
if(EXISTS ${BIG})
  message(FATAL_ERROR "a command stopped by SIGTERM wrote its output")
endif()
expect_no_temporary()
