# Docs against the generated tables (label docs): the "Limits" sections of docs/rtl.md and
# docs/hls.md and every "only 8 paths" sentence against the engine support table of
# scripts/params/gen_params.py (csgm_configs.json).
add_test(NAME Docs.Limits
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_limits.py
                 --json ${CSGM_GEN_DIR}/csgm_configs.json --root ${CMAKE_SOURCE_DIR})
add_test(NAME Docs.Limits.SelfTest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_limits.py
                 --json ${CSGM_GEN_DIR}/csgm_configs.json --root ${CMAKE_SOURCE_DIR} --self-test)
set_tests_properties(Docs.Limits Docs.Limits.SelfTest PROPERTIES LABELS docs TIMEOUT 60)
