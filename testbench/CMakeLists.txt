# Tests.  Labels: model, hls, rtl, eval, cli, docs; `full` marks long runs left out of the default
# `ctest -LE full` (run them with `ctest -L full`).
include(GoogleTest)

# Real data: ../shared/datasets next to the checkout, or $CSGM_DATASETS at run time.
get_filename_component(CSGM_DATASETS_DEFAULT ${CMAKE_SOURCE_DIR}/../shared/datasets ABSOLUTE)
set(CSGM_DATASETS_DIR ${CSGM_DATASETS_DEFAULT} CACHE PATH "Middlebury datasets (tests skip where absent)")
set(CSGM_OPENCV_DATA_DIR /usr/share/doc/opencv-doc/examples/data CACHE PATH "opencv-doc example data (Aloe)")

add_library(csgm_test_support INTERFACE)
target_compile_definitions(csgm_test_support INTERFACE
  CSGM_DATASETS_DIR="${CSGM_DATASETS_DIR}" CSGM_OPENCV_DATA_DIR="${CSGM_OPENCV_DATA_DIR}"
  CSGM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CSGM_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_include_directories(csgm_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

foreach(sub model common rtl icarus hls cli refine bench fuzz fpga axi formal ip cocotb docs)
  add_subdirectory(${sub})
endforeach()
