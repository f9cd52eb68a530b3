# Timing flows that must not rot (label fpga; docs/resources.md "Clock rate"):
#   TimingXc7.small.csgm_sgm_path   scripts/fpga/stage_timing.py with Debian's yosys: one path unit
#                                   between registers through synth_xilinx -abc9, ABC9's Del parsed
#   PnrEcp5.small.csgm_p2_table     scripts/fpga/pnr_ecp5.py: synth_ecp5 + nextpnr-ecp5 (PyPI,
#                                   scripts/install_fpga_tools.sh) out of context, Fmax reported
# Each reports SKIPPED (exit 77) where its tools are absent.
set(_fpga_py ${CMAKE_SOURCE_DIR}/testbench/fpga/check_fpga_flow.py)
add_test(NAME TimingXc7.small.csgm_sgm_path
         COMMAND ${Python3_EXECUTABLE} ${_fpga_py} timing --config small --module csgm_sgm_path
                 --gen ${CSGM_GEN_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/timing_small)
add_test(NAME PnrEcp5.small.csgm_p2_table
         COMMAND ${Python3_EXECUTABLE} ${_fpga_py} pnr --config small --module csgm_p2_table
                 --gen ${CSGM_GEN_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/pnr_small)
set_tests_properties(TimingXc7.small.csgm_sgm_path PnrEcp5.small.csgm_p2_table PROPERTIES
                     LABELS fpga TIMEOUT 900 SKIP_RETURN_CODE 77)
