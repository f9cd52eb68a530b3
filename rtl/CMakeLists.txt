# RTL: the lint / Yosys / Icarus tests.  The Verilated libraries (one per (top, configuration),
# shared by every test executable and the csgm "rtl" engine of sim/rtl) come from csgm_verilate().  The source list is rtl/csgm_top.f; the
# configuration package comes first, from ${CSGM_GEN_DIR}/<config>/csgm_params_pkg.sv.
include(${CMAKE_CURRENT_SOURCE_DIR}/csgm_verilate.cmake)

foreach(cfg ${CSGM_RTL_CONFIGS})
  if(NOT EXISTS ${CSGM_GEN_DIR}/${cfg}/csgm_params_pkg.sv)
    message(FATAL_ERROR "CSGM_RTL_CONFIGS names '${cfg}', which scripts/params/csgm_params.toml does not define")
  endif()
endforeach()

# ---- lint and Yosys: every configuration in CSGM_RTL_CONFIGS ----------------------------------
find_program(CSGM_YOSYS yosys)
find_program(CSGM_IVERILOG iverilog)
# a missing tool leaves its tests registered and reported as skipped, with the reason
include(${CMAKE_SOURCE_DIR}/testbench/support/csgm_skipped_test.cmake)
csgm_tool_usable(_have_yosys "${CSGM_YOSYS}")
csgm_tool_usable(_have_iverilog "${CSGM_IVERILOG}")
# lint and elaborate also the configurations that are not simulated (d128: 128 disparities, p4: 4 paths,
# t_k4, t_k8: the K-row wavefront; t_fwdq, t_k4q, ultra96: lossy forward sums; t_l4, t_l8q, pynqz2: lane folding, pynqz2 with 4 paths)
set(CSGM_RTL_LINT_CONFIGS "${CSGM_RTL_CONFIGS};d128;p4;t_k4;t_k8;t_fwdq;t_k4q;ultra96;t_l4;t_l8q;pynqz2" CACHE STRING "Configurations linted and read by Yosys")
list(REMOVE_DUPLICATES CSGM_RTL_LINT_CONFIGS)
foreach(cfg ${CSGM_RTL_LINT_CONFIGS})
  add_test(NAME RtlLint.${cfg}
           COMMAND ${VERILATOR_BIN} --lint-only -Wall --top-module csgm_top
                   ${CSGM_RTL_WAIVERS} ${CSGM_GEN_DIR}/${cfg}/csgm_params_pkg.sv
                   -F ${CSGM_RTL_DIR}/csgm_top.f)
  set_tests_properties(RtlLint.${cfg} PROPERTIES LABELS rtl TIMEOUT 300)
  if(_have_yosys)
    string(REPLACE ";" " " _srcs "${CSGM_GEN_DIR}/${cfg}/csgm_params_pkg.sv;${CSGM_RTL_SOURCES}")
    add_test(NAME RtlYosys.${cfg}
             COMMAND ${CSGM_YOSYS} -q -p "read_verilog -sv ${_srcs}; hierarchy -check -top csgm_top; proc; check -assert")
    # Yosys reads every configuration; the default set reads the four whose RTL differs most
    # (small, default, the wavefront t_k4, the lossy sums t_fwdq, the folded t_l4), the rest are label full
    if(cfg MATCHES "^(small|default|t_k4|t_fwdq|t_l4)$")
      set_tests_properties(RtlYosys.${cfg} PROPERTIES LABELS rtl TIMEOUT 600)
    else()
      set_tests_properties(RtlYosys.${cfg} PROPERTIES LABELS "rtl;full" TIMEOUT 600)
    endif()
  else()
    csgm_skipped_test(NAME RtlYosys.${cfg} LABELS rtl REASON "yosys not found (CSGM_YOSYS=${CSGM_YOSYS}), install it with apt-get install yosys")
  endif()
  if(NOT _have_yosys AND (cfg STREQUAL "small" OR cfg STREQUAL "default"))
    csgm_skipped_test(NAME RtlYosysMemories.${cfg} LABELS rtl REASON "yosys not found (CSGM_YOSYS=${CSGM_YOSYS}), install it with apt-get install yosys")
  endif()
  if(_have_yosys AND (cfg STREQUAL "small" OR cfg STREQUAL "default"))
    # the eight RAMs (census, two aggregate line buffers, stripe buffer, reorder, two fill row
    # buffers, median) are inferred as memories with a registered read port; the P2 table is the
    # ninth memory (8 combinational read ports, registers)
    add_test(NAME RtlYosysMemories.${cfg}
             COMMAND ${CSGM_YOSYS} -q -p "read_verilog -sv ${_srcs}; hierarchy -check -top csgm_top; proc; flatten; opt; memory -nomap; select -assert-count 9 t:$mem_v2; select -assert-count 8 t:$mem_v2 r:RD_CLK_ENABLE=1'1 %i; select -assert-count 1 t:$mem_v2 r:RD_PORTS=8 %i")
    # default: the same RAM instances as small at other sizes, 4 minutes (label full)
    if(cfg STREQUAL "default")
      set_tests_properties(RtlYosysMemories.${cfg} PROPERTIES LABELS "rtl;full" TIMEOUT 900)
    else()
      set_tests_properties(RtlYosysMemories.${cfg} PROPERTIES LABELS rtl TIMEOUT 600)
    endif()
  endif()
  if(_have_iverilog)
    add_test(NAME RtlIcarus.${cfg}
             COMMAND ${CSGM_IVERILOG} -g2012 -o ${CMAKE_CURRENT_BINARY_DIR}/icarus_${cfg}.vvp -s csgm_top
                     ${CSGM_GEN_DIR}/${cfg}/csgm_params_pkg.sv ${CSGM_RTL_SOURCES})
    set_tests_properties(RtlIcarus.${cfg} PROPERTIES LABELS rtl TIMEOUT 600)
  else()
    csgm_skipped_test(NAME RtlIcarus.${cfg} LABELS rtl
                      REASON "iverilog not found (CSGM_IVERILOG=${CSGM_IVERILOG}), install it with apt-get install iverilog")
  endif()
endforeach()
