# SPDX-License-Identifier: BSD-3-Clause
# One folder = one module = one library target, sast::<folder>. A module sees only its own
# headers and those of the modules it DEPENDS on: its include folder (in the build tree) holds a
# link to its own source folder alone, and the others come through target_link_libraries. An
# include in the wrong direction (sim including planner, say) therefore fails to compile.
#
#   core <- problems, robot, sim;  robot <- motion;  motion, sim <- planner;
#   io (core, robot), validate (robot, sim), bench (planner, problems, io) above.
function(sast_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  set(target sast_${name})
  add_library(${target} ${M_SOURCES})
  add_library(sast::${name} ALIAS ${target})
  set(include_dir ${PROJECT_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${include_dir}/sast)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${include_dir}/sast/${name} SYMBOLIC)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${include_dir}>)
  list(TRANSFORM M_DEPENDS PREPEND sast::)
  target_link_libraries(${target} PUBLIC ${M_DEPENDS} ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
endfunction()

add_subdirectory(core)
add_subdirectory(problems)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(motion)
add_subdirectory(planner)
add_subdirectory(io)
add_subdirectory(validate)
add_subdirectory(bench)

add_library(sast INTERFACE)
add_library(sast::sast ALIAS sast)
target_link_libraries(sast INTERFACE sast::core sast::problems sast::robot sast::sim sast::motion
                                     sast::planner sast::io sast::validate sast::bench)
