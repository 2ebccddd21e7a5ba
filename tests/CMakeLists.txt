find_package(Catch2 2 REQUIRED)
include(Catch)

# One executable for the whole suite; ctest sees each TEST_CASE. The oracle check has its own program (below).
file(GLOB HEELTOE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM HEELTOE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_pinocchio_oracle.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_contact_oracle.cpp)
add_executable(heeltoe_tests main.cpp ${HEELTOE_TEST_SOURCES})
target_link_libraries(heeltoe_tests PRIVATE heeltoe heeltoe_flags Catch2::Catch2)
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

# The layers that the build enforces: probes that must and must not compile against one layer's target (tests/layers).
add_subdirectory(layers)
