# cocotb + cocotbext-axi (a third party's AXI4-Lite master and AXI4-Stream models as the client,
# docs/integration.md "cocotb"): Cocotb.small runs test_csgm_axi.py on Tsukuba at scale 0.25
# (96 x 72, the small configuration's largest frame) and compares every pixel with the model's maps.
# SKIPPED (exit 77) where build/ip-venv has no cocotb / cocotbext-axi (scripts/install_ip_tools.sh)
# or the pair is absent.  Label rtl.
set(CSGM_IP_VENV ${CMAKE_SOURCE_DIR}/build/ip-venv CACHE PATH "venv of scripts/install_ip_tools.sh (fusesoc, cocotb)")
set(_pair ${CSGM_DATASETS_DIR}/middlebury2003/tsukuba)
add_test(NAME Cocotb.small
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_cocotb.sh ${CSGM_IP_VENV} ${CMAKE_SOURCE_DIR} ${CSGM_GEN_DIR}
                 $<TARGET_FILE:csgm> ${CMAKE_CURRENT_BINARY_DIR}/work ${_pair}/left.png ${_pair}/right.png 0.25)
set_tests_properties(Cocotb.small PROPERTIES LABELS rtl TIMEOUT 900 SKIP_RETURN_CODE 77)
