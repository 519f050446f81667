# cmake --install into a scratch prefix, then the installed module imported
# from its site folder there (and nothing else on the path) meshes a surface.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
set(module_dir ${WORK}/prefix/${SITE})
file(GLOB installed ${module_dir}/hexcomb*.so)
if(NOT installed)
  message(FATAL_ERROR "no hexcomb module installed in ${module_dir}")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${module_dir} ${PYTHON} -c
    "import sys, hexcomb; assert hexcomb.__file__.startswith('${module_dir}'), hexcomb.__file__; r = hexcomb.read_surface(sys.argv[1]).mesh(); print(r.hex_count, r.source, r.certified)"
    ${SURFACE}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "1 grown database True\n")
  message(FATAL_ERROR "installed module printed '${out}' (exit ${rc}): ${err}")
endif()
