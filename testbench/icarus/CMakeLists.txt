# 4-state check of csgm_top under Icarus (docs/reliability.md): RtlIcarusX.<cfg> (label rtl).
# icarus_vectors_<cfg> writes the runtime values, two frames and the model's words; the test
# compiles tb_csgm_top_x.sv with the configuration package and rtl/csgm_top.f and runs it.
if(NOT CSGM_BUILD_RTL)
  return()
endif()
find_program(CSGM_IVERILOG iverilog)
find_program(CSGM_VVP vvp)
set(CSGM_ICARUS_X_CONFIGS "small" CACHE STRING "Configurations run under Icarus with X checking")
include(${CMAKE_SOURCE_DIR}/testbench/support/csgm_skipped_test.cmake)
csgm_tool_usable(_have_iverilog "${CSGM_IVERILOG}")
csgm_tool_usable(_have_vvp "${CSGM_VVP}")
if(NOT _have_iverilog OR NOT _have_vvp)
  message(STATUS "iverilog/vvp not found: RtlIcarusX tests registered as skipped")
  foreach(cfg ${CSGM_ICARUS_X_CONFIGS})
    csgm_skipped_test(NAME RtlIcarusX.${cfg} LABELS rtl
                      REASON "iverilog/vvp not found (CSGM_IVERILOG=${CSGM_IVERILOG}, CSGM_VVP=${CSGM_VVP}), install it with apt-get install iverilog")
  endforeach()
  return()
endif()
include(${CMAKE_SOURCE_DIR}/rtl/csgm_verilate.cmake)  # CSGM_RTL_SOURCES: the csgm_top.f list
foreach(cfg ${CSGM_ICARUS_X_CONFIGS})
  set(_gen icarus_vectors_${cfg})
  add_executable(${_gen} icarus_vectors.cpp)
  target_link_libraries(${_gen} PRIVATE csgm_rtl_tb_common csgm_model)
  target_compile_definitions(${_gen} PRIVATE CSGM_ICARUS_CONFIG=${CSGM_CONFIG_CAMEL_${cfg}})
  set(_vec ${CMAKE_CURRENT_BINARY_DIR}/vec_${cfg})
  set(_vvp ${CMAKE_CURRENT_BINARY_DIR}/tb_csgm_top_x_${cfg}.vvp)
  add_test(NAME RtlIcarusX.${cfg}.Vectors COMMAND ${_gen} ${_vec})
  set_tests_properties(RtlIcarusX.${cfg}.Vectors PROPERTIES LABELS rtl TIMEOUT 120 FIXTURES_SETUP icarus_x_${cfg})
  add_test(NAME RtlIcarusX.${cfg}.Build
           COMMAND ${CSGM_IVERILOG} -g2012 -o ${_vvp} -s tb_csgm_top_x ${CSGM_GEN_DIR}/${cfg}/csgm_params_pkg.sv
                   ${CSGM_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/tb_csgm_top_x.sv)
  set_tests_properties(RtlIcarusX.${cfg}.Build PROPERTIES LABELS rtl TIMEOUT 300 FIXTURES_SETUP icarus_x_${cfg})
  add_test(NAME RtlIcarusX.${cfg} COMMAND ${CSGM_VVP} -n ${_vvp} +vec=${_vec})
  set_tests_properties(RtlIcarusX.${cfg} PROPERTIES LABELS rtl TIMEOUT 900 FIXTURES_REQUIRED icarus_x_${cfg}
                       PASS_REGULAR_EXPRESSION "PASS: csgm_top under 4-state simulation"
                       FAIL_REGULAR_EXPRESSION "FAIL|ERROR|Error|error")
endforeach()
