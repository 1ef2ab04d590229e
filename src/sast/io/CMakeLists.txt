# SPDX-License-Identifier: BSD-3-Clause
# The files: problem YAML, plan JSON, the HTML replay, writing files.
sast_module(io SOURCES file_io.cpp problem_io.cpp plan_io.cpp html_view.cpp trajectory_io.cpp DEPENDS core robot
            PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

if(NOT SAST_WITH_VIEWER)
  # htmlView() then says that this build has no viewer (docs/architecture.md: minimal builds).
  target_compile_definitions(sast_io PRIVATE SAST_WITHOUT_VIEWER)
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
target_sources(sast_io PRIVATE ${SAST_VIEWER_CPP})
