# SPDX-License-Identifier: Apache-2.0
# Firmware stub: cross builds only (cmake/arm-none-eabi.cmake). One replay
# image per configuration; each prints its torques and its instruction counts.
#   float build (CPG_FIXED_POINT OFF): board mps2-an386 (Cortex-M4F)
#   fixed build (CPG_FIXED_POINT ON):  board microbit (Cortex-M0, stand-in for M0+)
if(CPG_FIXED_POINT)
  set(_fw_board_default microbit)
else()
  set(_fw_board_default mps2-an386)
endif()
set(CPG_FW_BOARD ${_fw_board_default} CACHE STRING "QEMU machine: mps2-an386 or microbit")
if(CPG_FW_BOARD STREQUAL "mps2-an386")
  set(_fw_ld ${CMAKE_CURRENT_SOURCE_DIR}/mps2/mps2_an386.ld)
  set(_fw_sysclk 25000000u)
elseif(CPG_FW_BOARD STREQUAL "microbit")
  set(_fw_ld ${CMAKE_CURRENT_SOURCE_DIR}/mps2/microbit.ld)
  set(_fw_sysclk 16000000u)
else()
  message(FATAL_ERROR "CPG_FW_BOARD must be mps2-an386 or microbit")
endif()

# memset/memcpy and the start-up loops must not be turned into calls to memset/memcpy
set_source_files_properties(mps2/libc_min.c mps2/startup.c PROPERTIES
  COMPILE_OPTIONS -fno-tree-loop-distribute-patterns)

# per-function stack usage of the library (.su files next to the objects)
target_compile_options(cpg PRIVATE -fstack-usage)
# the images are linked at fixed addresses: no position-independent code (which
# libcpg/CMakeLists.txt turns on for the Python extension) and no GOT loads
set_target_properties(cpg PROPERTIES POSITION_INDEPENDENT_CODE OFF)

# Optimisation level per libcpg source (no CPU flags here): "file.c=-O3;other.c=-O2",
# appended after the build type's level; "default" is the list below, "" none.
# The M4F configuration is MinSizeRel (-Os) with these (scripts/bench_firmware.sh
# measures the trade-off against plain -O3 and -Os): in lwr.c (kernel basis and
# prediction) and osc.c, -Os with a larger inlining limit inlines the small
# per-kernel helpers (lwr_psi, lwr_window_start, lwr_basis_matches, cpg_wrap_2pi)
# without growing the cold paths; pd.c at -O2; controller.c keeps -Os but takes -O2's
# block layout (stc, the hot path falls through: 1,807 -> 1,797 instructions a tick
# for 8 B). The fixed-point build is -O3 (Release) with dmp.c at -O2 (the
# Cortex-M0 runtime tick 6,015 -> 5,995 instructions: fewer spills in the DMP
# step). lwr.c was at -O2 for the learning tick's stack (the RLS chain's frames,
# painted 552 -> 488 B); with the unchecked kernel window (src/lwr.c) -O3 keeps
# it at 496 B and saves 32 instructions a tick, so it is back at -O3.
set(CPG_FW_SOURCE_OPT "default" CACHE STRING
  "per-source optimisation of libcpg in the firmware build (file.c=flags;...)")
set(_fw_source_opt "${CPG_FW_SOURCE_OPT}")
if(_fw_source_opt STREQUAL "default")
  if(CPG_FIXED_POINT)
    set(_fw_source_opt "dmp.c=-O2")
  else()
    set(_fw_source_opt "lwr.c=-Os --param=max-inline-insns-size=40"
      "osc.c=-Os --param=max-inline-insns-size=40" "pd.c=-O2"
      "controller.c=-Os -freorder-blocks-algorithm=stc")
  endif()
endif()
foreach(_e IN LISTS _fw_source_opt)
  string(FIND "${_e}" "=" _eq)
  string(SUBSTRING "${_e}" 0 ${_eq} _src)
  math(EXPR _eq "${_eq} + 1")
  string(SUBSTRING "${_e}" ${_eq} -1 _opt)
  separate_arguments(_opt)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/libcpg/src/${_src} TARGET_DIRECTORY cpg
    PROPERTIES COMPILE_OPTIONS "${_opt}")
endforeach()

# extra arguments: more compile definitions of the image (e.g. FW_PAPER=1)
function(cpg_fw_image name n_basis learn)
  add_executable(${name} main.c hal_replay.c mps2/startup.c)
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF SUFFIX .elf)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/data)
  target_compile_definitions(${name} PRIVATE FW_N_BASIS=${n_basis} FW_LEARN=${learn}
    FW_SYSCLK_HZ=${_fw_sysclk} ${ARGN})
  target_compile_options(${name} PRIVATE ${CPG_WARNING_FLAGS} -ffp-contract=off -fstack-usage)
  target_link_options(${name} PRIVATE -L${CMAKE_CURRENT_SOURCE_DIR}/mps2 -T${_fw_ld} -nostartfiles
    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  if(CPG_FIXED_POINT)
    # no libc, no libm, no soft-float library: libgcc only (64-bit multiply/divide)
    target_sources(${name} PRIVATE mps2/libc_min.c)
    target_link_options(${name} PRIVATE -nostdlib)
    target_link_libraries(${name} PRIVATE cpg::cpg gcc)
  else()
    target_link_libraries(${name} PRIVATE cpg::cpg m)
  endif()
  add_custom_command(TARGET ${name} POST_BUILD COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}>)
endfunction()

cpg_fw_image(cpg_fw 25 0)
cpg_fw_image(cpg_fw_n50 50 0)
# the images run the walking defaults (phase coupling k_c = 8 /s, main.c); this one the
# paper's reset-only network (bench_firmware.sh)
cpg_fw_image(cpg_fw_paper 25 0 FW_PAPER=1)
# and this one the sim's: with the level calibration, the retraction and the foot placement
cpg_fw_image(cpg_fw_sim 25 0 FW_SIM=1)
if(CPG_ONLINE_LEARNING)
  cpg_fw_image(cpg_fw_n25_learn 25 1)
  cpg_fw_image(cpg_fw_n25_learn_paper 25 1 FW_PAPER=1)
  cpg_fw_image(cpg_fw_n50_learn 50 1)
endif()

# per-primitive costs (bench_firmware.sh)
add_executable(cpg_fw_ops ops_bench.c hal_replay.c mps2/startup.c)
set_target_properties(cpg_fw_ops PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF SUFFIX .elf)
target_include_directories(cpg_fw_ops PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/data)
target_compile_options(cpg_fw_ops PRIVATE ${CPG_WARNING_FLAGS} -ffp-contract=off)
target_link_options(cpg_fw_ops PRIVATE -L${CMAKE_CURRENT_SOURCE_DIR}/mps2 -T${_fw_ld} -nostartfiles)
if(CPG_FIXED_POINT)
  target_sources(cpg_fw_ops PRIVATE mps2/libc_min.c)
  target_link_options(cpg_fw_ops PRIVATE -nostdlib)
  target_link_libraries(cpg_fw_ops PRIVATE cpg::cpg gcc)
else()
  target_link_libraries(cpg_fw_ops PRIVATE cpg::cpg m)
endif()
