cmake_minimum_required(VERSION 3.25)
project(census_sgm VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------------------------
# census-sgm: bit-exact census/stripe-SGM stereo core (model, HLS top, RTL, testbenches, csgm)
# ---------------------------------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CSGM_NATIVE "Build for the host CPU (-march=native); off = portable x86-64 baseline" OFF)
option(CSGM_BUILD_RTL "Build the Verilated RTL (needs verilator)" ON)
option(CSGM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
set(CSGM_RTL_CONFIGS "small;default" CACHE STRING "Configurations whose RTL is Verilated")

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-unused-label)
if(CSGM_NATIVE)
  add_compile_options(-march=native)
endif()
if(CSGM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (testbench/fuzz, scripts/run_fuzz.sh; clang): every library instrumented for
# coverage, with AddressSanitizer and UndefinedBehaviorSanitizer
option(CSGM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(CSGM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
string(APPEND CMAKE_CXX_FLAGS_RELEASE " -O3")

enable_testing()
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter)
find_package(Threads REQUIRED)

# ---- one source of truth for parameters: generated into the build tree --------------------
set(CSGM_PARAMS_TOML ${CMAKE_SOURCE_DIR}/scripts/params/csgm_params.toml)
set(CSGM_GEN_DIR ${CMAKE_BINARY_DIR}/generated)
set(CSGM_GEN_SCRIPT ${CMAKE_SOURCE_DIR}/scripts/params/gen_params.py)
# run once at configure time (so Verilator's configure-time pass sees the packages) ...
# (rtl/csgm_pkg.sv: the RTL's shared constants, written as C++ into csgm_pkg.hpp)
set(CSGM_RTL_PKG ${CMAKE_SOURCE_DIR}/rtl/csgm_pkg.sv)
execute_process(COMMAND ${Python3_EXECUTABLE} ${CSGM_GEN_SCRIPT} --toml ${CSGM_PARAMS_TOML} --out ${CSGM_GEN_DIR}
                        --rtl-pkg ${CSGM_RTL_PKG}
                RESULT_VARIABLE _gen_rc)
if(NOT _gen_rc EQUAL 0)
  message(FATAL_ERROR "parameter generation failed (see the message above)")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CSGM_PARAMS_TOML} ${CSGM_GEN_SCRIPT} ${CSGM_RTL_PKG})
include(${CSGM_GEN_DIR}/csgm_configs.cmake)
message(STATUS "census-sgm configurations: ${CSGM_CONFIG_NAMES}")

add_library(csgm_params INTERFACE)
target_include_directories(csgm_params INTERFACE ${CSGM_GEN_DIR})

# ---- dependencies (Debian packages, installed by scripts/install_deps.sh) ------------------
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(model)
add_subdirectory(hls)
add_subdirectory(testbench)
if(CSGM_BUILD_RTL)
  add_subdirectory(rtl)
endif()
# sim/ (the csgm command) after rtl/ and hls/: it links csgm_rtl_engine / csgm_hls_engine if they exist
add_subdirectory(sim)
