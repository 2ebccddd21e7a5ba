cmake_minimum_required(VERSION 3.16)
project(heeltoe VERSION 0.1.0 LANGUAGES CXX)

# Options.
option(HEELTOE_BUILD_TESTS "Build the test suite" ON)
option(HEELTOE_BUILD_APPS "Build the heeltoe command" ON)
option(HEELTOE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEELTOE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; tools/fuzz.sh)" OFF)
option(HEELTOE_NATIVE "Compile for this processor (-march=native); consumers must then use the same flags" OFF)
option(HEELTOE_PYTHON_MODULE "Build the Python package heeltoe (python/, nanobind; docs/python.md)" OFF)
set(HEELTOE_PYTHON "" CACHE FILEPATH "Python with Pinocchio (pin) and example-robot-data for the oracle tests")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Dependencies: Debian 12 packages only.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(SUNDIALS REQUIRED)

# Warnings and sanitizers, for heeltoe's own targets.
add_library(heeltoe_flags INTERFACE)
target_compile_options(heeltoe_flags INTERFACE -Wall -Wextra -Wpedantic)
if(HEELTOE_SANITIZE)
  target_compile_options(heeltoe_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(heeltoe_flags INTERFACE -fsanitize=address,undefined)
endif()
if(HEELTOE_FUZZ)
  # Coverage for libFuzzer in the library; the sanitizers turn memory errors and undefined behaviour into findings.
  target_compile_options(heeltoe_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined -g)
  target_link_options(heeltoe_flags INTERFACE -fsanitize=address,undefined)
endif()

# The library. GNUInstallDirs first: CMAKE_INSTALL_INCLUDEDIR is used in the include directories below.
include(GNUInstallDirs)
# One object library per layer, each seeing only its own and lower layers' headers (cmake/layers.cmake,
# docs/architecture.md); heeltoe is made of their objects.
include(cmake/layers.cmake)
# Shared by default, so that an outside project needs only Eigen to link it.
option(BUILD_SHARED_LIBS "Build heeltoe as a shared library" ON)
add_library(heeltoe ${HEELTOE_LAYER_OBJECTS})
add_library(heeltoe::heeltoe ALIAS heeltoe)
# Consumers of the installed package compile heeltoe's headers as C++17 too.
target_compile_features(heeltoe PUBLIC cxx_std_17)
target_include_directories(heeltoe PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(heeltoe PUBLIC Eigen3::Eigen PRIVATE ${urdfdom_LIBRARIES} SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared $<BUILD_INTERFACE:heeltoe_flags>)
if(HEELTOE_NATIVE)
  target_compile_options(heeltoe PUBLIC -march=native)
endif()
if(HEELTOE_SANITIZE OR HEELTOE_FUZZ)
  target_link_options(heeltoe INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)
endif()

# Installation: headers, library, CMake package (find_package(heeltoe) → heeltoe::heeltoe).
include(CMakePackageConfigHelpers)
install(DIRECTORY include/heeltoe DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS heeltoe EXPORT heeltoeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT heeltoeTargets NAMESPACE heeltoe:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/heeltoe)
configure_package_config_file(cmake/heeltoeConfig.cmake.in ${PROJECT_BINARY_DIR}/heeltoeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/heeltoe)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/heeltoeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/heeltoeConfig.cmake ${PROJECT_BINARY_DIR}/heeltoeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/heeltoe)
if(EXISTS ${PROJECT_SOURCE_DIR}/models)
  install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/heeltoe/models)
endif()
# The shipped scenarios beside the models: their `urdf = ../models/…` resolves there too.
if(EXISTS ${PROJECT_SOURCE_DIR}/scenarios)
  install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/heeltoe/scenarios)
endif()

if(HEELTOE_BUILD_APPS)
  add_subdirectory(apps)
  # The walking simulator's timing program (bench/walk; docs/benchmarks.md).
  add_subdirectory(bench/walk)
endif()
if(HEELTOE_PYTHON_MODULE)
  # The Python package, at the top beside apps/ (it binds every layer).
  add_subdirectory(python)
endif()
if(HEELTOE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEELTOE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
