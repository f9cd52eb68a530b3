# Shared pieces of the RTL testbenches (header-only): scoreboard, images, stage bench, trace names;
# the driver, stream agents and csgm_top runner are the product harness (sim/harness).
add_library(csgm_rtl_tb_common INTERFACE)
target_include_directories(csgm_rtl_tb_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csgm_rtl_tb_common INTERFACE csgm_rtl_harness csgm_test_support csgm_kernels)
