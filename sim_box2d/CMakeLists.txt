# SPDX-License-Identifier: Apache-2.0
# sim_box2d: the Box2D planar biped walking on libcpg (C++17).
enable_language(CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(box2d 2.4 REQUIRED)
include(GNUInstallDirs)

# -Wdouble-promotion is for libcpg (no double there); the sim computes in double on purpose.
set(CPG_SIM_WARNINGS -Wall -Wextra -pedantic -Wshadow)
if(CPG_WARNINGS_AS_ERRORS)
  list(APPEND CPG_SIM_WARNINGS -Werror)
endif()

# The default model (made by `python -m cpg fit`, see data/models/README.md): installed
# with the binary, and found in the source tree when the binary runs from a build.
set(CPG_SIM_MODEL_NAME subject01.cpgmodel)
set(CPG_SIM_MODEL_SOURCE ${PROJECT_SOURCE_DIR}/data/models/${CPG_SIM_MODEL_NAME})
set(CPG_SIM_MODEL_DIR ${CMAKE_INSTALL_DATADIR}/cpg/models)

# The robot, the model file, the closed loop and its outputs, shared by the binary,
# the C API and the tests.
add_library(cpg_sim STATIC
  src/biped.cpp
  src/config_table.cpp
  src/controller_def.cpp
  src/json.cpp
  src/log.cpp
  src/metrics.cpp
  src/model_file.cpp
  src/sensors.cpp
  src/summary.cpp
  src/terrain.cpp
  src/walker.cpp
  src/sim_api.cpp
)
target_include_directories(cpg_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cpg_sim PUBLIC cpg::cpg box2d::box2d)
target_compile_options(cpg_sim PRIVATE ${CPG_SIM_WARNINGS})
target_compile_definitions(cpg_sim PRIVATE
  CPG_SIM_INSTALLED_MODEL="${CMAKE_INSTALL_FULL_DATADIR}/cpg/models/${CPG_SIM_MODEL_NAME}"
  CPG_SIM_SOURCE_MODEL="${CPG_SIM_MODEL_SOURCE}")
set_target_properties(cpg_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(sim_box2d src/main.cpp)
target_include_directories(sim_box2d PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sim_box2d PRIVATE cpg_sim)
target_compile_options(sim_box2d PRIVATE ${CPG_SIM_WARNINGS})

install(TARGETS sim_box2d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CPG_SIM_MODEL_SOURCE} DESTINATION ${CPG_SIM_MODEL_DIR})

if(CPG_BUILD_TESTS)
  find_package(ZLIB REQUIRED) # the tests' independent CRC-32
  foreach(t sim_model model_file metrics disturbances plant_api)
    add_executable(test_${t} tests/test_${t}.cpp)
    target_include_directories(test_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(test_${t} PRIVATE cpg_sim ZLIB::ZLIB)
    target_compile_options(test_${t} PRIVATE ${CPG_SIM_WARNINGS})
  endforeach()
  add_test(NAME sim.model COMMAND test_sim_model ${PROJECT_SOURCE_DIR})
  add_test(NAME sim.model_file COMMAND test_model_file ${CPG_SIM_MODEL_SOURCE})
  add_test(NAME sim.metrics COMMAND test_metrics)
  add_test(NAME sim.disturbances COMMAND test_disturbances ${PROJECT_SOURCE_DIR})
  add_test(NAME sim.plant_api COMMAND test_plant_api ${CPG_SIM_MODEL_SOURCE})

  # The walks of the binary against hashes recorded before the plant API (same bit for bit).
  # The hashes are those of the float build; a Q16.16 build walks other bits (17 of 17 differ).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND AND NOT CPG_FIXED_POINT)
    add_test(NAME sim.same_log COMMAND ${Python3_EXECUTABLE}
      ${CMAKE_CURRENT_SOURCE_DIR}/tests/same_log.py $<TARGET_FILE:sim_box2d>)
  endif()

  # The binary end to end: --help names the default model it uses, a 3 s walk of the
  # default model started from another directory, and bad input.
  add_test(NAME sim.cli_help COMMAND sim_box2d --help)
  set_tests_properties(sim.cli_help PROPERTIES PASS_REGULAR_EXPRESSION "default [^\n]*${CPG_SIM_MODEL_NAME}")
  add_test(NAME sim.cli_walk COMMAND sim_box2d --duration 3 --quiet
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(sim.cli_walk PROPERTIES PASS_REGULAR_EXPRESSION "\"fell\": false")
  add_test(NAME sim.cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_bad_input.sh
    $<TARGET_FILE:sim_box2d> ${CPG_SIM_MODEL_SOURCE})
endif()
