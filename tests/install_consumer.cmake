# The install test: `cmake --install` the build tree into a fresh prefix, then configure, build and run the outside
# consumer of tests/consumer against that prefix only.
#   cmake -DBUILD_DIR=... -DCONSUMER_SOURCE=... -DWORK_DIR=... -DGENERATOR=... -DCXX_COMPILER=... [-DCXX_FLAGS=...]
#         [-DWITH_COMMAND=1: also run the installed heeltoe command]
#         [-DBUILD_TYPE=...] -P install_consumer.cmake
foreach(var BUILD_DIR CONSUMER_SOURCE WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_consumer.cmake: ${var} is not set")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${what} failed (${rc}): ${ARGN}")
  endif()
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${consumer_build} -G ${GENERATOR}
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)

# The package must come from the fresh prefix, not from the build tree or the system.
file(STRINGS ${consumer_build}/CMakeCache.txt heeltoe_dir REGEX "^heeltoe_DIR:")
string(REGEX REPLACE "^heeltoe_DIR:[A-Z]+=" "" heeltoe_dir "${heeltoe_dir}")
file(REAL_PATH "${heeltoe_dir}" heeltoe_dir)
file(REAL_PATH "${prefix}" real_prefix)
string(FIND "${heeltoe_dir}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "install test: the consumer found heeltoe in '${heeltoe_dir}', not under '${real_prefix}'")
endif()

run("building the consumer" ${CMAKE_COMMAND} --build ${consumer_build})
run("running the consumer" ${consumer_build}/heeltoe_consumer)

# The installed command starts from the prefix alone (its runpath finds the installed library, with no
# LD_LIBRARY_PATH) and reads the installed models.
if(WITH_COMMAND)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${prefix}/bin/heeltoe demo
    WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: the installed 'heeltoe demo' failed (${rc}): ${err}")
  endif()
  string(FIND "${out}" "from ${prefix}/bin/../share/heeltoe/models/maeba_biped/maeba_biped.urdf" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "install test: the installed 'heeltoe demo' did not load the installed model: ${out}")
  endif()
  # `heeltoe walk` without --scenario runs the installed copy of the paper's scenario (its URDF beside it).
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${prefix}/bin/heeltoe walk --end 0.05
    --state-csv ${WORK_DIR}/installed_walk_state.csv --events-csv ${WORK_DIR}/installed_walk_events.csv --quiet
    WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK_DIR}/installed_walk_state.csv)
    message(FATAL_ERROR "install test: the installed 'heeltoe walk' failed (${rc}): ${err}")
  endif()
endif()

# The installed `heeltoe view` needs no file beside it: its page (three.js and the viewer's script) is compiled in.
if(WITH_COMMAND)
  set(view_data ${CONSUMER_SOURCE}/../view)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${prefix}/bin/heeltoe view
      ${view_data}/floating_biped_state.csv --scenario ${view_data}/floating_biped.scn -o ${WORK_DIR}/floating.html
    WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: the installed 'heeltoe view' failed (${rc}): ${err}")
  endif()
  file(READ ${WORK_DIR}/floating.html page LIMIT 4000000)
  string(FIND "${page}" "id=\"heeltoe-replay\"" at)
  if(at EQUAL -1 AND NOT out MATCHES "without its page")
    message(FATAL_ERROR "install test: the installed 'heeltoe view' wrote no replay: ${out}")
  endif()
endif()
