# The streaming fixed-point model (header-only kernels) and its run-time wrapper.
add_library(csgm_kernels INTERFACE)
target_include_directories(csgm_kernels INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csgm_kernels INTERFACE csgm_params)

# configurations the model engine is built for (default: every one; a sanitizer or quick build can
# restrict it, e.g. -DCSGM_MODEL_CONFIGS="small;default")
set(CSGM_MODEL_CONFIGS "${CSGM_CONFIG_NAMES}" CACHE STRING "Configurations the csgm model engine is built for")
include(${CMAKE_SOURCE_DIR}/cmake/csgm_engine_configs.cmake)
csgm_engine_configs(engine CONFIGS ${CSGM_MODEL_CONFIGS} CACHE_VAR CSGM_MODEL_CONFIGS
                    TEMPLATE ${CMAKE_CURRENT_SOURCE_DIR}/src/engine_cfg.cpp.in
                    MACRO CSGM_MODEL_FOR_EACH_CONFIG HEADER model_engine_configs.hpp SOURCES _engine_srcs)

add_library(csgm_model STATIC src/runtime.cpp src/engine.cpp ${_engine_srcs})
target_include_directories(csgm_model PRIVATE src ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(csgm_model PUBLIC csgm_kernels)

# software refinement after the hardware pipeline (confidence, texture, segmentation, plane fit)
add_subdirectory(refine)

# the whole-frame reference (tests only)
add_subdirectory(ref)
