# Bounded proofs of the stream glue (docs/formal.md): label `formal`.  Yosys reads the properties
# (read_verilog -formal), ABC's bmc3 checks them to 40 cycles from reset; the self-tests apply the
# mutations of mutations.txt and require each named property to fail.  Without yosys / yosys-abc
# the tests report SKIPPED (exit code 77).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_fv ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_formal.py
        --gen-dir ${CSGM_GEN_DIR} --config small --depth 40)
# the framer: 18 properties and 7 covers, about a minute
add_test(NAME Formal.framer COMMAND ${_fv} --jobs framer --out ${CMAKE_CURRENT_BINARY_DIR}/framer)
# the framer's mutations: 19 mutants, each property killed at least once, about 3 minutes
add_test(NAME Formal.framer.selftest
         COMMAND ${_fv} --jobs framer --no-covers --selftest --timeout 300 --out ${CMAKE_CURRENT_BINARY_DIR}/framer_st)
# the output stage (csgm_median): 5 properties and 2 covers, about 3 minutes
add_test(NAME Formal.out_stage COMMAND ${_fv} --jobs out_stage --out ${CMAKE_CURRENT_BINARY_DIR}/out_stage)
add_test(NAME Formal.out_stage.selftest
         COMMAND ${_fv} --jobs out_stage --no-covers --selftest --timeout 300 --out ${CMAKE_CURRENT_BINARY_DIR}/out_stage_st)
# the protocol checker csgm_stream_check: no false alarm (sc_sound), no violation unflagged
# (sc_complete), proved for all depths by pdr, with its 6 mutations: about 10 s
add_test(NAME Formal.stream_check
         COMMAND ${_fv} --jobs sc_sound,sc_complete --selftest --out ${CMAKE_CURRENT_BINARY_DIR}/stream_check)
set_tests_properties(Formal.stream_check PROPERTIES LABELS "formal;rtl" TIMEOUT 300 SKIP_RETURN_CODE 77)
set_tests_properties(Formal.framer PROPERTIES LABELS "formal;rtl" TIMEOUT 600 SKIP_RETURN_CODE 77)
set_tests_properties(Formal.framer.selftest Formal.out_stage Formal.out_stage.selftest
                     PROPERTIES LABELS "formal;rtl;full" TIMEOUT 1800 SKIP_RETURN_CODE 77)
