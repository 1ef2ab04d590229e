# SPDX-License-Identifier: BSD-3-Clause
# One folder = one module = one library target, sast::<folder>. A module sees only its own
# headers and those of the modules it DEPENDS on: its include folder (in the build tree) holds a
# link to its own source folder alone, and the others come through target_link_libraries. An
# include in the wrong direction (sim including planner, say) therefore fails to compile.
#
#   core <- problems, robot, sim;  robot, sim <- motion;  motion, sim <- planner;
#   io (core), viewer (io, robot), validate (robot, sim, motion), experiments (planner, problems,
#   io, validate)
#   above (docs/architecture.md). viewer, the HTML replay, is the one target whose files are in
#   another's folder (io's: src/sast/io/CMakeLists.txt).
include(GNUInstallDirs)
function(sast_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  set(target sast_${name})
  add_library(${target} ${M_SOURCES})
  add_library(sast::${name} ALIAS ${target})
  set(include_dir ${PROJECT_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${include_dir}/sast)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${include_dir}/sast/${name} SYMBOLIC)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${include_dir}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  list(TRANSFORM M_DEPENDS PREPEND sast::)
  target_link_libraries(${target} PUBLIC ${M_DEPENDS} ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  target_compile_options(${target} PRIVATE ${SAST_WARNINGS})
  # Position-independent, so that a shared object (the Python module, a consumer's plugin) can
  # link the static libraries.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  install(TARGETS ${target} EXPORT sastTargets)
  # `cmake --install --strip` strips executables and shared objects only; the archives' debug
  # information (most of an unstripped RelWithDebInfo prefix: docs/architecture.md) goes too.
  install(CODE "if(CMAKE_INSTALL_DO_STRIP)
    execute_process(COMMAND ${CMAKE_STRIP} --strip-debug
      \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/$<TARGET_FILE_NAME:${target}>\")
  endif()")
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sast/${name}
          FILES_MATCHING PATTERN "*.h")
endfunction()

add_subdirectory(core)
add_subdirectory(problems)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(motion)
add_subdirectory(planner)
add_subdirectory(io)
add_subdirectory(validate)
add_subdirectory(experiments)

add_library(sast INTERFACE)
add_library(sast::sast ALIAS sast)
target_link_libraries(sast INTERFACE sast::core sast::problems sast::robot sast::sim sast::motion
                                     sast::planner sast::io sast::viewer sast::validate sast::experiments)
set_target_properties(sast PROPERTIES EXPORT_NAME sast)
install(TARGETS sast EXPORT sastTargets)

# The installed package: find_package(sast) gives the sast:: targets (examples/consumer).
include(CMakePackageConfigHelpers)
set(SAST_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sast)
install(EXPORT sastTargets NAMESPACE sast:: DESTINATION ${SAST_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sastConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/sastConfig.cmake
                              INSTALL_DESTINATION ${SAST_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sastConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sastConfig.cmake ${PROJECT_BINARY_DIR}/sastConfigVersion.cmake
        DESTINATION ${SAST_CMAKE_DIR})
