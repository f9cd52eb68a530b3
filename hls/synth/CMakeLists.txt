# csgm_synth: the synthesis-input writer behind `csgm synth` (templates in templates/, embedded at
# build time).  Tests (label hls): SynthInputs.* (tclsh parses / runs every generated tcl file with
# stub vendor commands) and SynthYosys.small (the Yosys flow on the small configuration).
file(GLOB _synth_tpls CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/templates/*.in)
set(_synth_tpl_cpp ${CMAKE_CURRENT_BINARY_DIR}/synth_templates.cpp)
add_custom_command(OUTPUT ${_synth_tpl_cpp}
                   COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.py ${_synth_tpl_cpp} ${_synth_tpls}
                   DEPENDS ${_synth_tpls} ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.py
                   COMMENT "Embedding the synthesis-input templates")
add_library(csgm_synth STATIC synth_writer.cpp ip_writer.cpp ${_synth_tpl_cpp})
target_include_directories(csgm_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csgm_synth PUBLIC csgm_model)
target_compile_definitions(csgm_synth PRIVATE CSGM_SYNTH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CSGM_SYNTH_GEN_DIR="${CSGM_GEN_DIR}")

# a small driver for the tests (the same function as `csgm synth`)
add_executable(csgm_synth_write synth_write_main.cpp)
target_link_libraries(csgm_synth_write PRIVATE csgm_synth)

# ---- tests --------------------------------------------------------------------------------
find_program(CSGM_TCLSH tclsh)
find_program(CSGM_YOSYS_BIN yosys)
file(READ ${CSGM_GEN_DIR}/csgm_configs.json _cfg_json)
string(JSON _part_xcup GET "${_cfg_json}" synth part_xcup)
string(JSON _part_xc7 GET "${_cfg_json}" synth part_xc7)
string(JSON _clock_ns GET "${_cfg_json}" synth clock_ns)
# the RTL top of the synthesis inputs
set(CSGM_SYNTH_TEST_TOP csgm_top)
foreach(cfg small default)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/inputs_${cfg})
  add_test(NAME SynthInputs.${cfg}.Write COMMAND csgm_synth_write ${cfg} ${_dir} ${CSGM_SYNTH_TEST_TOP})
  set_tests_properties(SynthInputs.${cfg}.Write PROPERTIES LABELS hls TIMEOUT 60 FIXTURES_SETUP synth_inputs_${cfg})
  if(CSGM_TCLSH)
    add_test(NAME SynthInputs.${cfg}.Tcl
             COMMAND ${CSGM_TCLSH} ${CMAKE_CURRENT_SOURCE_DIR}/test/check_synth_tcl.tcl ${_dir} ${cfg}
                     ${CSGM_CONFIG_CAMEL_${cfg}} ${_part_xcup} ${_part_xc7} ${_clock_ns} ${CSGM_SYNTH_TEST_TOP})
    set_tests_properties(SynthInputs.${cfg}.Tcl PROPERTIES LABELS hls TIMEOUT 60 FIXTURES_REQUIRED synth_inputs_${cfg})
  endif()
endforeach()
add_test(NAME SynthInputs.RejectsUnknownConfig COMMAND csgm_synth_write no_such_config ${CMAKE_CURRENT_BINARY_DIR}/inputs_none)
set_tests_properties(SynthInputs.RejectsUnknownConfig PROPERTIES LABELS hls WILL_FAIL TRUE)
# device presets and memory styles (--device, the package's Mem* lines, the fit script, the errors)
add_test(NAME SynthInputs.Device
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_synth_device.py $<TARGET_FILE:csgm_synth_write>
                 ${CSGM_GEN_DIR}/csgm_configs.json ${CMAKE_CURRENT_BINARY_DIR}/inputs_device)
set_tests_properties(SynthInputs.Device PROPERTIES LABELS hls TIMEOUT 120)
# the [memory] and [device.NAME] tables through the generator (styles everywhere, inheritance, errors)
add_test(NAME Params.MemoryAndDevices COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_params_memory.py ${CMAKE_SOURCE_DIR})
set_tests_properties(Params.MemoryAndDevices PROPERTIES LABELS hls TIMEOUT 120)
# the fit report's arithmetic, limiting resource and errors on hand-made Yosys stat reports
add_test(NAME FitReport.Arithmetic COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_fit_report.py)
set_tests_properties(FitReport.Arithmetic PROPERTIES LABELS hls TIMEOUT 60)
# the Yosys flow on the small configuration: synth_xilinx -family xcup, then the cell counts
include(${CMAKE_SOURCE_DIR}/testbench/support/csgm_skipped_test.cmake)
csgm_tool_usable(_have_yosys_bin "${CSGM_YOSYS_BIN}")
if(NOT _have_yosys_bin)
  csgm_skipped_test(NAME SynthYosys.small.${CSGM_SYNTH_TEST_TOP} LABELS hls
                    REASON "yosys not found (CSGM_YOSYS_BIN=${CSGM_YOSYS_BIN}), install it with apt-get install yosys")
else()
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/inputs_small)
  add_test(NAME SynthYosys.small.${CSGM_SYNTH_TEST_TOP}
           COMMAND sh -c "sh ${_dir}/yosys/run_yosys.sh xcup && ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/yosys_summary.py ${_dir}/reports/yosys_xcup_stat.txt --require LUT=1000 --require FF=500 --require BRAM18K=1")
  # (label full: the kv260Fit test below runs the same synthesis with the fit report in the default set)
  set_tests_properties(SynthYosys.small.${CSGM_SYNTH_TEST_TOP} PROPERTIES LABELS "hls;full" TIMEOUT 900
                       FIXTURES_REQUIRED synth_inputs_small)
  # every buffer's memory as Yosys infers it equals csgm::memory_bits (DIR/README.txt), bit for bit
  add_test(NAME SynthYosys.small.MemoryFormula
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/yosys_memories.py ${_dir} --require-equal)
  set_tests_properties(SynthYosys.small.MemoryFormula PROPERTIES LABELS hls TIMEOUT 600
                       FIXTURES_REQUIRED synth_inputs_small)
  # the fit flow for the KV260: the stripe buffer of small (768 words of 232 bits) in UltraRAM
  # (4 URAM288 of 4096 x 72), the fit report written
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/inputs_small_kv260)
  add_test(NAME SynthYosys.small.kv260Fit
           COMMAND sh -c "$<TARGET_FILE:csgm_synth_write> small ${_dir} ${CSGM_SYNTH_TEST_TOP} kv260 >/dev/null && sh ${_dir}/yosys/run_yosys.sh fit && ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/yosys_summary.py ${_dir}/reports/yosys_fit_stat.txt --require URAM288=4 --require LUT=1000 && test -s ${_dir}/reports/fit.json && grep -q '^limiting resource: ' ${_dir}/reports/fit.txt")
  set_tests_properties(SynthYosys.small.kv260Fit PROPERTIES LABELS hls TIMEOUT 900)
endif()

# the `csgm synth` subcommand (sim/CMakeLists.txt links it into the csgm command when it exists)
add_library(csgm_synth_cli STATIC synth_cli.cpp)
target_link_libraries(csgm_synth_cli PUBLIC csgm_synth CLI11::CLI11)
