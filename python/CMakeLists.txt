# The Python package heeltoe (docs/python.md): the extension module heeltoe._heeltoe on nanobind, linked to the
# library of this build, and the package's Python files, staged together in <build>/python/heeltoe so that the
# build tree is an importable package (tools/setup.sh puts <build>/python on the venv's path). scikit-build-core
# (`pip install .`, pyproject.toml) runs this same file and installs the staged package into the wheel.
# The project's Python (HEELTOE_PYTHON, the venv of tools/python_env.sh) unless scikit-build-core names one.
if(HEELTOE_PYTHON AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE ${HEELTOE_PYTHON})
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_VARIABLE nanobind_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE nanobind_rc)
if(NOT nanobind_rc EQUAL 0)
  message(FATAL_ERROR "HEELTOE_PYTHON_MODULE needs nanobind in ${Python_EXECUTABLE} "
    "(tools/python_env.sh installs it; or pip install nanobind==3.1.0)")
endif()
find_package(nanobind CONFIG REQUIRED PATHS "${nanobind_dir}" NO_DEFAULT_PATH)

set(package_dir ${PROJECT_BINARY_DIR}/python/heeltoe)
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
nanobind_add_module(heeltoe_python NB_STATIC ${binding_sources})
target_link_libraries(heeltoe_python PRIVATE heeltoe heeltoe_flags)
set_target_properties(heeltoe_python PROPERTIES OUTPUT_NAME _heeltoe LIBRARY_OUTPUT_DIRECTORY ${package_dir})
if(BUILD_SHARED_LIBS)
  # The installed module finds the library installed beside it.
  set_target_properties(heeltoe_python PROPERTIES INSTALL_RPATH "$ORIGIN")
endif()

# The package's Python files, copied next to the module whenever they change.
file(GLOB_RECURSE package_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/heeltoe
  ${CMAKE_CURRENT_SOURCE_DIR}/heeltoe/*.py ${CMAKE_CURRENT_SOURCE_DIR}/heeltoe/py.typed)
set(staged "")
foreach(file IN LISTS package_files)
  add_custom_command(OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/heeltoe/${file} ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/heeltoe/${file} COMMENT "Staging heeltoe/${file}" VERBATIM)
  list(APPEND staged ${package_dir}/${file})
endforeach()
add_custom_target(heeltoe_python_files ALL DEPENDS ${staged})

# Type stubs from the module's signatures and docstrings, so that an editor completes and explains.
nanobind_add_stub(heeltoe_python_stub MODULE heeltoe._heeltoe OUTPUT ${package_dir}/_heeltoe.pyi
  PYTHON_PATH ${PROJECT_BINARY_DIR}/python DEPENDS heeltoe_python heeltoe_python_files)

# The wheel: the staged package (and, with a shared library, the library beside the module).
install(TARGETS heeltoe_python LIBRARY DESTINATION heeltoe COMPONENT python)
install(DIRECTORY ${package_dir}/ DESTINATION heeltoe COMPONENT python
  FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)
if(BUILD_SHARED_LIBS)
  install(TARGETS heeltoe LIBRARY DESTINATION heeltoe COMPONENT python)
endif()
