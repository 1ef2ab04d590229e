# SPDX-License-Identifier: BSD-3-Clause
# The Python module `sast` (docs/python.md): build/python/sast*.so, installed under
# SAST_PYTHON_INSTALL_DIR of the prefix. Tests: python/tests (pytest), label python.
pybind11_add_module(sast_python module.cpp)
set_target_properties(sast_python PROPERTIES OUTPUT_NAME sast LIBRARY_OUTPUT_DIRECTORY
                                             ${PROJECT_BINARY_DIR}/python)
target_compile_options(sast_python PRIVATE ${SAST_WARNINGS})
target_link_libraries(sast_python PRIVATE sast::sast spdlog::spdlog)

set(SAST_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "Where `cmake --install` puts the Python module, relative to the prefix (as pip --prefix; Debian's /usr: lib/python3/dist-packages)")
install(TARGETS sast_python LIBRARY DESTINATION ${SAST_PYTHON_INSTALL_DIR})

if(BUILD_TESTING)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(FATAL_ERROR "The Python tests need pytest (Debian: python3-pytest; scripts/deps)")
  endif()
  # One CTest test per file, so that ctest -j runs them side by side.
  file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(file ${test_files})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(python.${name} PROPERTIES
      LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SAST_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;SAST_EXECUTABLE=$<TARGET_FILE:sast_cli>")
  endforeach()
endif()
