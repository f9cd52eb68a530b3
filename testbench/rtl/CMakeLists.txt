# RTL tests: each stage against the matching model stage (small configuration, label rtl), the
# whole pipeline on random and real pairs (rtl; long runs on the default configuration: full).
if(NOT CSGM_BUILD_RTL)
  return()
endif()
include(${CMAKE_SOURCE_DIR}/rtl/csgm_verilate.cmake)

# csgm_rtl_test(<name> <top> <config> <sources...> [LABELS l...] [RTL f.sv ...]): a GoogleTest
# executable on one Verilated top; RTL names test-only modules added to the csgm_top.f sources.
function(csgm_rtl_test name top cfg)
  cmake_parse_arguments(T "" "" "LABELS;RTL" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS rtl)
  endif()
  csgm_verilate(${top} ${cfg} EXTRA_SOURCES ${T_RTL})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE csgm_vl_${top}_${cfg} csgm_rtl_tb_common csgm_model GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CSGM_RTL_CONFIG=${cfg})
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 120 TIMEOUT 3600)
endfunction()

csgm_rtl_test(test_census_rtl csgm_census small test_census.cpp)
csgm_rtl_test(test_cost_rtl csgm_cost small test_cost.cpp)
csgm_rtl_test(test_sgm_path_rtl csgm_sgm_path small test_sgm_path.cpp)
csgm_rtl_test(test_aggregate_rtl csgm_aggregate small test_aggregate.cpp)
csgm_rtl_test(test_wta_rtl csgm_wta small test_wta.cpp)
csgm_rtl_test(test_lr_check_rtl csgm_lr_check_fold small test_lr_check.cpp)
csgm_rtl_test(test_reorder_rtl csgm_reorder small test_reorder.cpp)
csgm_rtl_test(test_fill_rtl csgm_fill small test_fill.cpp)
csgm_rtl_test(test_median_rtl csgm_median small test_median.cpp)

# the whole core
csgm_rtl_test(test_pipeline_rtl csgm_top small test_pipeline.cpp)
target_link_libraries(test_pipeline_rtl PRIVATE ${OpenCV_LIBS})
# csgm_params_export (test only, not in csgm_top.f): the package values as ports, read back in C++
csgm_rtl_test(test_params_export_rtl csgm_params_export small test_params_export.cpp
              RTL ${CMAKE_SOURCE_DIR}/rtl/csgm_params_export.sv)
csgm_rtl_test(test_bad_stream_rtl csgm_top small test_bad_stream.cpp)
target_link_libraries(test_bad_stream_rtl PRIVATE ${OpenCV_LIBS})
# random fault mixes, resets, long runs (docs/reliability.md): FaultsRtl.* (label rtl, about a
# minute) and the soak FaultsRtlSoak.* (labels rtl and full)
csgm_verilate(csgm_top small)
add_executable(test_faults_rtl test_faults.cpp)
target_link_libraries(test_faults_rtl PRIVATE csgm_vl_csgm_top_small csgm_rtl_tb_common csgm_model GTest::gtest_main
                      ${OpenCV_LIBS})
target_compile_definitions(test_faults_rtl PRIVATE CSGM_RTL_CONFIG=small)
gtest_discover_tests(test_faults_rtl TEST_FILTER "FaultsRtl.*" PROPERTIES LABELS rtl DISCOVERY_TIMEOUT 120 TIMEOUT 900)
gtest_discover_tests(test_faults_rtl TEST_FILTER "FaultsRtlSoak.*" TEST_LIST csgm_faults_soak_tests
                     PROPERTIES LABELS full DISCOVERY_TIMEOUT 120 TIMEOUT 7200)
set(_soak_labels ${CMAKE_CURRENT_BINARY_DIR}/csgm_faults_soak_labels.cmake)
file(WRITE ${_soak_labels} [=[
foreach(t IN LISTS csgm_faults_soak_tests)
  set_tests_properties(${t} PROPERTIES LABELS "rtl;full")
endforeach()
]=])
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_soak_labels})
add_executable(test_rtl_engine test_rtl_engine.cpp)
target_link_libraries(test_rtl_engine PRIVATE csgm_rtl_engine csgm_rtl_tb_common csgm_model GTest::gtest_main)
gtest_discover_tests(test_rtl_engine PROPERTIES LABELS rtl DISCOVERY_TIMEOUT 120 TIMEOUT 600)


# the default configuration (64 disparities): long runs, label full
if("default" IN_LIST CSGM_RTL_CONFIGS)
  csgm_rtl_test(test_pipeline_default_rtl csgm_top default test_pipeline_default.cpp LABELS rtl full)
  target_link_libraries(test_pipeline_default_rtl PRIVATE ${OpenCV_LIBS})
endif()
# 128 disparities: only when d128 is in CSGM_RTL_CONFIGS (a large model; label full)
if("d128" IN_LIST CSGM_RTL_CONFIGS)
  csgm_rtl_test(test_pipeline_d128_rtl csgm_top d128 test_pipeline_d128.cpp LABELS rtl full)
  target_link_libraries(test_pipeline_d128_rtl PRIVATE ${OpenCV_LIBS})
endif()
# 4 paths: only when p4 is in CSGM_RTL_CONFIGS (label full)
if("p4" IN_LIST CSGM_RTL_CONFIGS)
  csgm_rtl_test(test_pipeline_p4_rtl csgm_top p4 test_pipeline_p4.cpp LABELS rtl full)
  target_link_libraries(test_pipeline_p4_rtl PRIVATE ${OpenCV_LIBS})
endif()

# lane-folded board-size configurations (default_l16: default with 16 lanes; pynqz2): only when in
# CSGM_RTL_CONFIGS (large models, label full)
foreach(_fc default_l16:DefaultL16 pynqz2:Pynqz2)
  string(REPLACE ":" ";" _fc ${_fc})
  list(GET _fc 0 _cfg)
  list(GET _fc 1 _camel)
  if(_cfg IN_LIST CSGM_RTL_CONFIGS)
    csgm_verilate(csgm_top ${_cfg})
    add_executable(test_pipeline_fold_rtl_${_cfg} test_pipeline_fold.cpp)
    target_link_libraries(test_pipeline_fold_rtl_${_cfg} PRIVATE csgm_vl_csgm_top_${_cfg} csgm_rtl_tb_common csgm_model
                          GTest::gtest_main ${OpenCV_LIBS})
    target_compile_definitions(test_pipeline_fold_rtl_${_cfg} PRIVATE CSGM_RTL_CONFIG=${_cfg} CSGM_TEST_CFG=${_camel}
                               CSGM_TEST_TOP=Vcsgm_top_${_cfg} CSGM_TEST_TOP_HEADER="Vcsgm_top_${_cfg}.h")
    gtest_discover_tests(test_pipeline_fold_rtl_${_cfg} TEST_PREFIX "${_cfg}." PROPERTIES LABELS "rtl;full"
                         DISCOVERY_TIMEOUT 120 TIMEOUT 7200)
  endif()
endforeach()

# the K-row wavefront (rows_interleave = K > 1, docs/rtl.md): the aggregate and pipeline suites on
# t_k2, t_k4 and t_k8 (small with K = 2, 4, 8), test names prefixed with the configuration
function(csgm_rtl_test_cfg name top cfg camel src)
  csgm_verilate(${top} ${cfg})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE csgm_vl_${top}_${cfg} csgm_rtl_tb_common csgm_model GTest::gtest_main
                        ${OpenCV_LIBS})
  target_compile_definitions(${name} PRIVATE CSGM_RTL_CONFIG=${cfg} CSGM_TEST_CFG=${camel}
                             CSGM_TEST_TOP=V${top}_${cfg} CSGM_TEST_TOP_HEADER="V${top}_${cfg}.h")
  gtest_discover_tests(${name} TEST_PREFIX "${cfg}." PROPERTIES LABELS rtl DISCOVERY_TIMEOUT 120 TIMEOUT 3600)
endfunction()
# The suites of the test configurations below (the schedule variants of `small`); the sanitizer job
# (scripts/run_sanitize.sh) leaves them out: their C++ is the same testbench code as small's.
option(CSGM_RTL_VARIANT_SUITES "Build the RTL suites of t_k2, t_k4, t_k8, t_fwdq, t_k4q" ON)
if(CSGM_RTL_VARIANT_SUITES)
# (t_k8: K = StripeRows, 1.146 cycles per pixel until the passes overlap: the aggregate suite
# only, whose timing test allows the passes' ragged ends)
foreach(_k t_k2 t_k4 t_k8)
  string(REPLACE "t_k" "TK" _camel ${_k})
  csgm_rtl_test_cfg(test_aggregate_rtl_${_k} csgm_aggregate ${_k} ${_camel} test_aggregate.cpp)
  if(NOT _k STREQUAL "t_k8")
    csgm_rtl_test_cfg(test_pipeline_rtl_${_k} csgm_top ${_k} ${_camel} test_pipeline.cpp)
  endif()
endforeach()
# lossy forward sums (t_fwdq: fwd_bits = 4, fwd_shift = 1): the aggregate and whole-core suites
# again on that configuration, test names prefixed t_fwdq.
csgm_rtl_test_cfg(test_aggregate_rtl_t_fwdq csgm_aggregate t_fwdq TFwdq test_aggregate.cpp)
csgm_rtl_test_cfg(test_pipeline_rtl_t_fwdq csgm_top t_fwdq TFwdq test_pipeline.cpp)
# both: the wavefront's backward passes carry the expanded forward sums
csgm_rtl_test_cfg(test_aggregate_rtl_t_k4q csgm_aggregate t_k4q TK4q test_aggregate.cpp)
# lane folding (lanes < max_disp, docs/rtl.md "Lane folding"): t_l4 (4 lanes, 4 beats per pixel)
# and t_l8q (8 lanes and the lossy forward sums): the aggregate and whole-core suites
csgm_rtl_test_cfg(test_aggregate_rtl_t_l4 csgm_aggregate t_l4 TL4 test_aggregate.cpp)
csgm_rtl_test_cfg(test_pipeline_rtl_t_l4 csgm_top t_l4 TL4 test_pipeline.cpp)
csgm_rtl_test_cfg(test_aggregate_rtl_t_l8q csgm_aggregate t_l8q TL8q test_aggregate.cpp)
csgm_rtl_test_cfg(test_pipeline_rtl_t_l8q csgm_top t_l8q TL8q test_pipeline.cpp)
# the folded LR / RL minimum alone, on chains of random steps (csgm_path_min)
csgm_rtl_test_cfg(test_path_min_rtl_t_l4 csgm_path_min t_l4 TL4 test_path_min.cpp)
csgm_rtl_test_cfg(test_path_min_rtl_t_l8q csgm_path_min t_l8q TL8q test_path_min.cpp)
endif()

# lane folding (issue 14): csgm_wta_fold, the winner-takes-all stage over a beat stream, on the
# folded test configurations t_l4 (F = 4) and t_l8q (F = 2) and on small (F = 1: csgm_wta's
# words, with CSGM_RTL_FOLD_F1_SUITES), test names prefixed with the configuration; lint
# (Verilator -Wall), Yosys and Icarus with csgm_wta_fold as the top (also for F = 1)
if(CSGM_RTL_VARIANT_SUITES)
  csgm_rtl_test_cfg(test_wta_fold_rtl_t_l4 csgm_wta_fold t_l4 TL4 test_wta_fold.cpp)
  csgm_rtl_test_cfg(test_wta_fold_rtl_t_l8q csgm_wta_fold t_l8q TL8q test_wta_fold.cpp)
endif()
# the F = 1 case of the folded modules (a beat is a pixel; csgm_top never instantiates them so):
# their suites on small only with -DCSGM_RTL_FOLD_F1_SUITES=ON (three more Verilated models)
option(CSGM_RTL_FOLD_F1_SUITES "Build the folded stages' suites on small (F = 1)" OFF)
if(CSGM_RTL_VARIANT_SUITES AND CSGM_RTL_FOLD_F1_SUITES)
  csgm_rtl_test_cfg(test_wta_fold_rtl_small csgm_wta_fold small Small test_wta_fold.cpp)
endif()
foreach(_cfg t_l4 t_l8q small)
  add_test(NAME RtlLintWtaFold.${_cfg}
           COMMAND ${VERILATOR_BIN} --lint-only -Wall --top-module csgm_wta_fold
                   ${CSGM_RTL_WAIVERS} ${CSGM_GEN_DIR}/${_cfg}/csgm_params_pkg.sv -F ${CSGM_RTL_DIR}/csgm_top.f)
  set_tests_properties(RtlLintWtaFold.${_cfg} PROPERTIES LABELS rtl TIMEOUT 300)
  if(CSGM_YOSYS)
    string(REPLACE ";" " " _srcs "${CSGM_GEN_DIR}/${_cfg}/csgm_params_pkg.sv;${CSGM_RTL_SOURCES}")
    add_test(NAME RtlYosysWtaFold.${_cfg}
             COMMAND ${CSGM_YOSYS} -q -p "read_verilog -sv ${_srcs}; hierarchy -check -top csgm_wta_fold; proc; check -assert")
    set_tests_properties(RtlYosysWtaFold.${_cfg} PROPERTIES LABELS rtl TIMEOUT 600)
  endif()
  if(CSGM_IVERILOG)
    add_test(NAME RtlIcarusWtaFold.${_cfg}
             COMMAND ${CSGM_IVERILOG} -g2012 -o ${CMAKE_CURRENT_BINARY_DIR}/icarus_wta_fold_${_cfg}.vvp
                     -s csgm_wta_fold ${CSGM_GEN_DIR}/${_cfg}/csgm_params_pkg.sv ${CSGM_RTL_SOURCES})
    set_tests_properties(RtlIcarusWtaFold.${_cfg} PROPERTIES LABELS rtl TIMEOUT 600)
  endif()
endforeach()

# lane folding (issue 14): csgm_cost_fold and csgm_lr_check_fold against the model stages on the
# folded test configurations t_l4 (Lanes 4, F = 4), t_l8q (Lanes 8, F = 2) and small (F = 1: a beat
# is a pixel; with CSGM_RTL_FOLD_F1_SUITES), test names prefixed with the configuration
# (t_l4.Small/CostFoldRtl...).  Also linted, read by Yosys and elaborated by Icarus as tops of their
# own (csgm_top instantiates them for F > 1 only).
foreach(_fold t_l4:TL4 t_l8q:TL8q small:Small)
  string(REPLACE ":" ";" _fold ${_fold})
  list(GET _fold 0 _cfg)
  list(GET _fold 1 _camel)
  if(CSGM_RTL_VARIANT_SUITES AND (NOT _cfg STREQUAL "small" OR CSGM_RTL_FOLD_F1_SUITES))
    csgm_rtl_test_cfg(test_cost_fold_rtl_${_cfg} csgm_cost_fold ${_cfg} ${_camel} test_cost_fold.cpp)
    csgm_rtl_test_cfg(test_lr_check_fold_rtl_${_cfg} csgm_lr_check_fold ${_cfg} ${_camel} test_lr_check_fold.cpp)
  endif()
  foreach(_top csgm_cost_fold csgm_lr_check_fold)
    add_test(NAME RtlLintFold.${_top}.${_cfg}
             COMMAND ${VERILATOR_BIN} --lint-only -Wall --top-module ${_top}
                     ${CSGM_RTL_WAIVERS} ${CSGM_GEN_DIR}/${_cfg}/csgm_params_pkg.sv -F ${CSGM_RTL_DIR}/csgm_top.f)
    set_tests_properties(RtlLintFold.${_top}.${_cfg} PROPERTIES LABELS rtl TIMEOUT 300)
    string(REPLACE ";" " " _srcs "${CSGM_GEN_DIR}/${_cfg}/csgm_params_pkg.sv;${CSGM_RTL_SOURCES}")
    if(CSGM_YOSYS)
      add_test(NAME RtlYosysFold.${_top}.${_cfg}
               COMMAND ${CSGM_YOSYS} -q -p "read_verilog -sv ${_srcs}; hierarchy -check -top ${_top}; proc; check -assert")
      set_tests_properties(RtlYosysFold.${_top}.${_cfg} PROPERTIES LABELS rtl TIMEOUT 600)
    endif()
    if(CSGM_IVERILOG)
      add_test(NAME RtlIcarusFold.${_top}.${_cfg}
               COMMAND ${CSGM_IVERILOG} -g2012 -o ${CMAKE_CURRENT_BINARY_DIR}/icarus_${_top}_${_cfg}.vvp -s ${_top}
                       ${CSGM_GEN_DIR}/${_cfg}/csgm_params_pkg.sv ${CSGM_RTL_SOURCES})
      set_tests_properties(RtlIcarusFold.${_top}.${_cfg} PROPERTIES LABELS rtl TIMEOUT 600)
    endif()
  endforeach()
endforeach()
