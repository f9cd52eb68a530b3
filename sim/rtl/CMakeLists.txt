# csgm_rtl_engine: the "rtl" engine of the csgm command: the Verilated csgm_top of every
# configuration of CSGM_RTL_CONFIGS driven through the harness (sim/harness, csgm_rtl_harness).
include(${CMAKE_SOURCE_DIR}/rtl/csgm_verilate.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/csgm_engine_configs.cmake)

csgm_engine_configs(rtl_engine CONFIGS ${CSGM_RTL_CONFIGS} CACHE_VAR CSGM_RTL_CONFIGS
                    TEMPLATE ${CMAKE_CURRENT_LIST_DIR}/rtl_engine_cfg.cpp.in
                    MACRO CSGM_RTL_FOR_EACH_CONFIG HEADER rtl_engine_configs.hpp SOURCES _cfg_srcs)
set(_libs "")
foreach(cfg ${CSGM_RTL_CONFIGS})
  csgm_verilate(csgm_top ${cfg})
  list(APPEND _libs csgm_vl_csgm_top_${cfg})
endforeach()

add_library(csgm_rtl_engine STATIC ${CMAKE_CURRENT_LIST_DIR}/rtl_engine.cpp ${_cfg_srcs})
target_include_directories(csgm_rtl_engine PUBLIC ${CMAKE_CURRENT_LIST_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(csgm_rtl_engine PUBLIC csgm_model PRIVATE csgm_rtl_harness ${_libs})
