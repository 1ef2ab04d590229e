# SPDX-License-Identifier: BSD-3-Clause
# The Python package `sast` (docs/python.md): build/python/sast/, the compiled module
# _sast*.so beside python/sast/'s __init__.py and py.typed and the type stubs __init__.pyi that
# python/stubgen.py writes from the module after each link; installed under
# SAST_PYTHON_INSTALL_DIR of the prefix (component python), and built by setup.py for
# `pip install .`. Tests: python/tests (pytest), label python.
pybind11_add_module(sast_python module.cpp)
set(package_dir ${PROJECT_BINARY_DIR}/python/sast)
set_target_properties(sast_python PROPERTIES OUTPUT_NAME _sast LIBRARY_OUTPUT_DIRECTORY
                                             ${package_dir})
target_compile_options(sast_python PRIVATE ${SAST_WARNINGS})
target_link_libraries(sast_python PRIVATE sast::sast spdlog::spdlog)
set(package_files ${CMAKE_CURRENT_SOURCE_DIR}/sast/__init__.py
                  ${CMAKE_CURRENT_SOURCE_DIR}/sast/py.typed)
add_custom_command(
  TARGET sast_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy ${package_files} ${package_dir}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stubgen.py
          ${PROJECT_BINARY_DIR}/python ${package_dir}/__init__.pyi
  COMMENT "The package sast: __init__.py, py.typed and the stubs __init__.pyi"
  VERBATIM)

set(SAST_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "Where `cmake --install` puts the Python module, relative to the prefix (as pip --prefix; Debian's /usr: lib/python3/dist-packages)")
install(TARGETS sast_python LIBRARY DESTINATION ${SAST_PYTHON_INSTALL_DIR}/sast COMPONENT python)
install(FILES ${package_files} ${package_dir}/__init__.pyi
        DESTINATION ${SAST_PYTHON_INSTALL_DIR}/sast COMPONENT python)

if(BUILD_TESTING)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(FATAL_ERROR "The Python tests need pytest (Debian: python3-pytest; scripts/deps)")
  endif()
  # test_package.py builds the package (setup.py) in a build directory beside this one, at the
  # same depth and with the same type and -Werror, so that ccache's entries serve it.
  set(package_env "SAST_SOURCE_DIR=${PROJECT_SOURCE_DIR};SAST_BUILD_DIR=${PROJECT_BINARY_DIR}-pip;SAST_CMAKE_ARGS=-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DSAST_WERROR=${SAST_WERROR}")
  # One CTest test per file, so that ctest -j runs them side by side.
  file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(file ${test_files})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(python.${name} PROPERTIES
      LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SAST_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;SAST_EXECUTABLE=$<TARGET_FILE:sast_cli>;${package_env}")
  endforeach()
  # A build of the module from scratch where ccache has nothing for it (33-71 s with ccache).
  set_tests_properties(python.test_package PROPERTIES TIMEOUT 1800)
endif()
