# sim_box2d: the Box2D planar biped walking on libcpg (C++17).
enable_language(CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(box2d 2.4 REQUIRED)

# -Wdouble-promotion is for libcpg (no double there); the sim computes in double on purpose.
set(CPG_SIM_WARNINGS -Wall -Wextra -pedantic -Wshadow)
if(CPG_WARNINGS_AS_ERRORS)
  list(APPEND CPG_SIM_WARNINGS -Werror)
endif()

# The model, the learning path and the closed loop, shared by the binary,
# the C API and the tests.
add_library(cpg_sim STATIC
  src/biped.cpp
  src/learn.cpp
  src/walker.cpp
  src/sim_api.cpp
)
target_include_directories(cpg_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cpg_sim PUBLIC cpg::cpg box2d::box2d)
target_compile_options(cpg_sim PRIVATE ${CPG_SIM_WARNINGS})
set_target_properties(cpg_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(sim_box2d src/main.cpp)
target_link_libraries(sim_box2d PRIVATE cpg_sim)
target_compile_options(sim_box2d PRIVATE ${CPG_SIM_WARNINGS})

if(CPG_BUILD_TESTS)
  add_executable(test_sim_model tests/test_sim_model.cpp)
  target_include_directories(test_sim_model PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(test_sim_model PRIVATE cpg_sim)
  target_compile_options(test_sim_model PRIVATE ${CPG_SIM_WARNINGS})
  add_test(NAME sim.model COMMAND test_sim_model ${PROJECT_SOURCE_DIR})
endif()

if(CPG_BUILD_TESTS)
  # The binary end to end: --help, and a 3 s walk from standing learned from the bundled demo.
  add_test(NAME sim.cli_help COMMAND sim_box2d --help)
  set_tests_properties(sim.cli_help PROPERTIES PASS_REGULAR_EXPRESSION "--omega0")
  add_test(NAME sim.cli_walk COMMAND sim_box2d --duration 3
    --demo ${PROJECT_SOURCE_DIR}/data/gait/opensim_subject01_walk_right_cycle.csv)
  set_tests_properties(sim.cli_walk PROPERTIES PASS_REGULAR_EXPRESSION "\"fell\": false")
  # Bad input (options out of range, NaN, missing or corrupted files): message and exit != 0.
  add_test(NAME sim.cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_bad_input.sh
    $<TARGET_FILE:sim_box2d> ${PROJECT_SOURCE_DIR}/data/gait/opensim_subject01_walk_right_cycle.csv)
endif()
