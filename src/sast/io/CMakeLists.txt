# SPDX-License-Identifier: BSD-3-Clause
# The files: problem YAML, plan JSON, the joint trajectory, writing files.
sast_module(io SOURCES file_io.cpp problem_io.cpp plan_io.cpp trajectory_io.cpp DEPENDS core
            PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

# The HTML replay (html_view.h) is a module of its own, sast::viewer: it alone needs the robot
# (the page draws the arm's collision primitives) and, at build time, Node.js (the bundled
# viewer), so io links neither. Its two files stay in this folder, so that its header keeps its
# path, sast/io/html_view.h, for its users (cli, python, tests) and is installed with io's.
add_library(sast_viewer html_view.cpp)
add_library(sast::viewer ALIAS sast_viewer)
target_link_libraries(sast_viewer PUBLIC sast::io PRIVATE sast::robot nlohmann_json::nlohmann_json)
target_compile_options(sast_viewer PRIVATE ${SAST_WARNINGS})
set_target_properties(sast_viewer PROPERTIES EXPORT_NAME viewer POSITION_INDEPENDENT_CODE ON)
install(TARGETS sast_viewer EXPORT sastTargets)

if(NOT SAST_WITH_VIEWER)
  # htmlView() then says that this build has no viewer (docs/architecture.md: minimal builds).
  target_compile_definitions(sast_viewer PRIVATE SAST_WITHOUT_VIEWER)
  return()
endif()

# The HTML replay's viewer (web/): bundled with three.js by esbuild at build time and compiled
# into the library as a string, so that `sast view` needs neither Node.js nor a network.
set(SAST_WEB_DIR ${PROJECT_SOURCE_DIR}/web)
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE)
  message(FATAL_ERROR "Node.js (node) not found: it bundles the HTML viewer. Run scripts/deps, "
                      "or configure with -DSAST_WITH_VIEWER=OFF.")
endif()
foreach(package three esbuild)
  if(NOT EXISTS ${SAST_WEB_DIR}/node_modules/${package}/package.json)
    message(FATAL_ERROR "web/node_modules/${package} is missing: run scripts/deps "
                        "(it runs npm ci in web/), or configure with -DSAST_WITH_VIEWER=OFF.")
  endif()
endforeach()
set(SAST_VIEWER_SOURCES
  ${SAST_WEB_DIR}/build.mjs
  ${SAST_WEB_DIR}/package-lock.json
  ${SAST_WEB_DIR}/src/main.js
  ${SAST_WEB_DIR}/src/panel.js
  ${SAST_WEB_DIR}/src/shapes.js
  ${SAST_WEB_DIR}/src/viewer.css)
set(SAST_VIEWER_CPP ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp)
add_custom_command(
  OUTPUT ${SAST_VIEWER_CPP}
  COMMAND ${NODE_EXECUTABLE} ${SAST_WEB_DIR}/build.mjs ${SAST_VIEWER_CPP}
  DEPENDS ${SAST_VIEWER_SOURCES}
  COMMENT "Bundling the HTML viewer (web/) into viewer_bundle.cpp"
  VERBATIM)
target_sources(sast_viewer PRIVATE ${SAST_VIEWER_CPP})
