find_package(Catch2 2 REQUIRED)
include(Catch)

# One executable for the whole suite; ctest sees each TEST_CASE. The oracle check has its own program (below).
file(GLOB HEELTOE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM HEELTOE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_pinocchio_oracle.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_contact_oracle.cpp)
# catch_discover_tests cuts a test case's name at ';' (CMake's list separator): the test it adds names no test case
# and passes without running anything. Such a name is refused here.
foreach(source ${HEELTOE_TEST_SOURCES})
  file(STRINGS ${source} cut_names REGEX "TEST_CASE\\(\"[^\"]*[;]")
  if(cut_names)
    message(FATAL_ERROR "${source}: a TEST_CASE name holds ';', which ctest would cut (use a comma): ${cut_names}")
  endif()
endforeach()
add_executable(heeltoe_tests main.cpp ${HEELTOE_TEST_SOURCES})
target_link_libraries(heeltoe_tests PRIVATE heeltoe heeltoe_flags Catch2::Catch2)
# test_second_order_linear_solver.cpp drives CVODE's linear solver through SUNDIALS' own objects.
target_link_libraries(heeltoe_tests PRIVATE SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
  SUNDIALS::sunlinsoldense_shared)
target_include_directories(heeltoe_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(heeltoe_tests PRIVATE HEELTOE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  HEELTOE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
if(HEELTOE_SANITIZE)
  # A leak inside urdfdom that heeltoe cannot reach (see lsan.supp).
  catch_discover_tests(heeltoe_tests PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
else()
  catch_discover_tests(heeltoe_tests)
endif()

# Pinocchio oracle: per robot of oracle/robots.txt, a fixture writes Pinocchio's reference into the build tree and
# heeltoe_oracle_check compares heeltoe against it (tests/oracle/README.md). Without a reference file the check
# exits 77, which ctest reports as skipped.
add_executable(heeltoe_oracle_check test_pinocchio_oracle.cpp)
target_link_libraries(heeltoe_oracle_check PRIVATE heeltoe heeltoe_flags Catch2::Catch2)
set(HEELTOE_ORACLE_SAMPLES 20 CACHE STRING "Random states per robot in the Pinocchio oracle tests")
if(HEELTOE_PYTHON)
  execute_process(COMMAND ${HEELTOE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/oracle/robot_path.py
    OUTPUT_VARIABLE oracle_robots RESULT_VARIABLE oracle_rc ERROR_VARIABLE oracle_err
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT oracle_rc EQUAL 0)
    message(FATAL_ERROR "HEELTOE_PYTHON=${HEELTOE_PYTHON} cannot find example-robot-data's robots: ${oracle_err}"
      "Make the environment with tools/python_env.sh, or configure with -DHEELTOE_PYTHON= to turn the oracle off.")
  endif()
  # The 3-D simulator's Talos tests (tests/test_talos_simulation.cpp) read its URDF from the same environment.
  target_compile_definitions(heeltoe_tests PRIVATE
    HEELTOE_TALOS_URDF="${oracle_robots}/talos_data/robots/talos_full_v2.urdf")
  set(oracle_out ${CMAKE_CURRENT_BINARY_DIR}/oracle)
  file(MAKE_DIRECTORY ${oracle_out})
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/robots.txt oracle_lines)
  set(oracle_count 0)
  foreach(line IN LISTS oracle_lines)
    string(STRIP "${line}" line)
    if(line STREQUAL "" OR line MATCHES "^#")
      continue()
    endif()
    separate_arguments(fields UNIX_COMMAND "${line}")
    list(GET fields 0 urdf_rel)
    list(GET fields 1 base)
    get_filename_component(robot ${urdf_rel} NAME_WE)
    set(name ${robot}_${base})
    set(urdf ${oracle_robots}/${urdf_rel})
    set(ref ${oracle_out}/${name}.txt)
    add_test(NAME oracle_reference_${name}
      COMMAND ${HEELTOE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/oracle/pinocchio_reference.py --urdf ${urdf}
        --base ${base} --samples ${HEELTOE_ORACLE_SAMPLES} --seed 1 --out ${ref})
    set_tests_properties(oracle_reference_${name} PROPERTIES FIXTURES_SETUP oracle_${name} LABELS oracle)
    add_test(NAME oracle_${name} COMMAND heeltoe_oracle_check ${ref} ${urdf} ${base})
    set_tests_properties(oracle_${name} PROPERTIES FIXTURES_REQUIRED oracle_${name} SKIP_RETURN_CODE 77
      LABELS oracle)
    math(EXPR oracle_count "${oracle_count} + 1")
  endforeach()
  message(STATUS "heeltoe: Pinocchio oracle tests on ${oracle_count} robots (python: ${HEELTOE_PYTHON})")
  # Spatial contacts: Talos with both feet flat and sticking against constraintDynamics (two 6-D contacts).
  set(contact_ref ${oracle_out}/talos_contact.txt)
  set(contact_urdf ${oracle_robots}/talos_data/robots/talos_full_v2.urdf)
  add_test(NAME oracle_reference_contact_talos
    COMMAND ${HEELTOE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/oracle/pinocchio_contact_reference.py --urdf ${contact_urdf}
      --feet left_sole_link,right_sole_link --samples ${HEELTOE_ORACLE_SAMPLES} --seed 1 --out ${contact_ref})
  set_tests_properties(oracle_reference_contact_talos PROPERTIES FIXTURES_SETUP oracle_contact_talos LABELS oracle)
  add_test(NAME oracle_contact_talos COMMAND heeltoe_contact_oracle_check ${contact_ref} ${contact_urdf})
  set_tests_properties(oracle_contact_talos PROPERTIES FIXTURES_REQUIRED oracle_contact_talos SKIP_RETURN_CODE 77
    LABELS oracle)
else()
  message(STATUS "heeltoe: HEELTOE_PYTHON is empty, so the Pinocchio oracle tests are off "
    "(tools/test.sh turns them on; or pass -DHEELTOE_PYTHON=<python with pin and example-robot-data>)")
  # Shown by ctest as skipped, so that a run without the oracle says so.
  add_test(NAME oracle_pinocchio COMMAND heeltoe_oracle_check ${CMAKE_CURRENT_BINARY_DIR}/no-oracle-reference
    none fixed)
  set_tests_properties(oracle_pinocchio PROPERTIES SKIP_RETURN_CODE 77 LABELS oracle)
endif()

# The Python package's tests (tests/python, pytest): one ctest test per file, with the build's package on the path
# and the command for the CSV comparisons. They need the module (HEELTOE_PYTHON_MODULE) and the venv's Python.
if(HEELTOE_PYTHON_MODULE AND HEELTOE_PYTHON AND HEELTOE_BUILD_APPS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test IN LISTS python_tests)
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python_${name} COMMAND ${HEELTOE_PYTHON} -m pytest -q -p no:cacheprovider ${test}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    # A bound on each file (the studies start clusters of worker processes): a hang fails, never stalls CI.
    set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HEELTOE_CLI=$<TARGET_FILE:heeltoe_cli>")
  endforeach()
  list(LENGTH python_tests python_count)
  message(STATUS "heeltoe: ${python_count} Python test files (tests/python)")
elseif(HEELTOE_PYTHON_MODULE)
  message(STATUS "heeltoe: the Python tests need HEELTOE_PYTHON (the venv of tools/python_env.sh)")
endif()

add_executable(heeltoe_contact_oracle_check test_contact_oracle.cpp)
target_link_libraries(heeltoe_contact_oracle_check PRIVATE heeltoe heeltoe_flags)

# Install test: install this build into a fresh prefix and build an outside project against it (tests/consumer).
set(consumer_flags "")
if(HEELTOE_SANITIZE)
  # The installed library needs the sanitizer runtimes, so the consumer is built with them too.
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test "-DGENERATOR=${CMAKE_GENERATOR}"
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${consumer_flags}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DWITH_COMMAND=$<TARGET_EXISTS:heeltoe_cli>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 300)

# `heeltoe walk` end to end: test_cmd_walk.cpp runs the command-line program.
if(TARGET heeltoe_cli)
  add_dependencies(heeltoe_tests heeltoe_cli)
  target_compile_definitions(heeltoe_tests PRIVATE HEELTOE_CLI="$<TARGET_FILE:heeltoe_cli>")
endif()

# heeltoe view (docs/viewer.md): the replay code is tested in test_view.cpp; the page's own logic under node
# (viewer_unit); and the page in Debian's headless Chromium (viewer_browser_*, web/viewer/test/browser.mjs) for the
# shipped feedback run (its 20 s walk and slide, written by heeltoe walk here) and for the hand-made 3-D rows of
# tests/view, its drawn feet against Pinocchio's kinematics of the CSV's rows (expected_feet.py). Without Chromium the
# browser tests are skipped (exit 77); tools/test.sh installs it.
if(TARGET heeltoe_view)
  target_link_libraries(heeltoe_tests PRIVATE heeltoe_view)
endif()
if(HEELTOE_NODE)
  add_test(NAME viewer_unit COMMAND ${HEELTOE_NODE} --test ${PROJECT_SOURCE_DIR}/web/viewer/test/unit.test.mjs)
  set_tests_properties(viewer_unit PROPERTIES LABELS viewer)
endif()
if(HEELTOE_VIEWER AND TARGET heeltoe_cli)
  set(view_out ${CMAKE_CURRENT_BINARY_DIR}/view)
  file(MAKE_DIRECTORY ${view_out})
  set(view_urdf ${PROJECT_SOURCE_DIR}/models/maeba_biped/maeba_biped.urdf)
  set(view_soles --sole right_sole:right_sole:-0.5:1.0 --sole left_sole:left_sole:-0.5:1.0)
  # Runs of two shipped scenarios, planar and 3-D; the pages find the shipped scenario by the state file's name.
  foreach(run feedback tumble)
    if(run STREQUAL feedback)
      set(scenario maeba_walk_feedback)
    else()
      set(scenario box_tumble)
    endif()
    add_test(NAME viewer_run_${run} COMMAND heeltoe_cli walk --quiet
      --scenario ${PROJECT_SOURCE_DIR}/scenarios/${scenario}.scn WORKING_DIRECTORY ${view_out})
    add_test(NAME viewer_page_${run} COMMAND heeltoe_cli view ${scenario}_state.csv WORKING_DIRECTORY ${view_out})
    set_tests_properties(viewer_run_${run} PROPERTIES FIXTURES_SETUP viewer_run_${run} LABELS viewer)
    set_tests_properties(viewer_page_${run} PROPERTIES FIXTURES_REQUIRED viewer_run_${run}
      FIXTURES_SETUP viewer_page_${run} LABELS viewer)
  endforeach()
  add_test(NAME viewer_page_floating COMMAND heeltoe_cli view ${CMAKE_CURRENT_SOURCE_DIR}/view/floating_biped_state.csv
    --scenario ${CMAKE_CURRENT_SOURCE_DIR}/view/floating_biped.scn -o ${view_out}/floating_biped.html)
  set_tests_properties(viewer_page_floating PROPERTIES FIXTURES_SETUP viewer_page_floating LABELS viewer)
  foreach(run feedback floating tumble)
    # Per run: its state file, robot, soles and page.
    set(urdf ${view_urdf})
    set(soles ${view_soles})
    if(run STREQUAL feedback)
      set(state ${view_out}/maeba_walk_feedback_state.csv)
      set(page ${view_out}/maeba_walk_feedback.html)
    elseif(run STREQUAL floating)
      set(state ${CMAKE_CURRENT_SOURCE_DIR}/view/floating_biped_state.csv)
      set(page ${view_out}/floating_biped.html)
    else()
      set(state ${view_out}/box_tumble_state.csv)
      set(page ${view_out}/box_tumble.html)
      set(urdf ${PROJECT_SOURCE_DIR}/models/box/box.urdf)
      set(soles --sole bottom:bottom:-0.25:0.25)
    endif()
    set(expected "")
    if(HEELTOE_PYTHON)
      add_test(NAME viewer_feet_${run} COMMAND ${HEELTOE_PYTHON} ${PROJECT_SOURCE_DIR}/web/viewer/test/expected_feet.py
        --urdf ${urdf} --state ${state} ${soles} --out ${view_out}/${run}_feet.json)
      set_tests_properties(viewer_feet_${run} PROPERTIES FIXTURES_SETUP viewer_feet_${run} LABELS viewer)
      if(NOT run STREQUAL floating)
        set_tests_properties(viewer_feet_${run} PROPERTIES FIXTURES_REQUIRED viewer_run_${run})
      endif()
      set(expected --expected ${view_out}/${run}_feet.json)
    endif()
    add_test(NAME viewer_browser_${run} COMMAND ${HEELTOE_NODE} ${PROJECT_SOURCE_DIR}/web/viewer/test/browser.mjs
      --page ${page} ${expected} --modules ${HEELTOE_WEB_MODULES} --screenshot ${view_out}/${run}.png)
    set(needs viewer_page_${run})
    if(HEELTOE_PYTHON)
      list(APPEND needs viewer_feet_${run})
    endif()
    set_tests_properties(viewer_browser_${run} PROPERTIES FIXTURES_REQUIRED "${needs}" SKIP_RETURN_CODE 77
      LABELS viewer TIMEOUT 300)
  endforeach()
endif()

# The layers that the build enforces: probes that must and must not compile against one layer's target (tests/layers).
add_subdirectory(layers)
