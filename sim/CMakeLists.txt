# sim/: the `csgm` command and the libraries it is made of, reused by the tests and later features.
#   csgm_io    image files -> grey pairs (docs/fixed_point.md s1), PFM / PNG readers and writers,
#              ground truth and masks, resampling, the staged output folder
#   csgm_eval  metrics, colour map, error picture, dataset discovery, the OpenCV StereoSGBM peer
#   csgm_cli   configuration resolution (--config/--set), engines, the subcommands run/eval/compare
#   csgm       bin/csgm: main.cpp only
#   csgm_rtl_harness  harness/: the Verilator driver, stream agents and csgm_top runner (header-only),
#              used by the "rtl" engine and by the RTL tests
#   csgm_rtl_engine   rtl/: the "rtl" engine (Verilated csgm_top per configuration of CSGM_RTL_CONFIGS)

add_library(csgm_io STATIC src/io.cpp src/out_dir.cpp)
target_include_directories(csgm_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csgm_io PUBLIC csgm_params opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(csgm_io SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

add_library(csgm_eval STATIC src/eval.cpp src/dataset.cpp src/peer.cpp)
target_link_libraries(csgm_eval PUBLIC csgm_io opencv_calib3d nlohmann_json::nlohmann_json)

add_library(csgm_cli STATIC src/config.cpp src/engines.cpp src/report.cpp src/verify.cpp src/cmd_run.cpp src/cmd_eval.cpp
                            src/cmd_compare.cpp src/cmd_configs.cpp src/cmd_options.cpp src/app.cpp src/plan.cpp src/refine_step.cpp)
target_link_libraries(csgm_cli PUBLIC csgm_eval csgm_model csgm_refine CLI11::CLI11 tomlplusplus::tomlplusplus Threads::Threads)

add_library(csgm_rtl_harness INTERFACE)
target_include_directories(csgm_rtl_harness INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_link_libraries(csgm_rtl_harness INTERFACE csgm_model)
if(CSGM_BUILD_RTL)
  add_subdirectory(rtl)
endif()

# Optional engines.  Static registrars in static libraries are dropped by the linker, so
# register_builtin_engines() (src/engines.cpp) calls each library's registration function
# explicitly; the top-level CMakeLists.txt adds sim/ after hls/ so the targets are known.
if(TARGET csgm_rtl_engine)
  target_link_libraries(csgm_cli PUBLIC csgm_rtl_engine)
  target_compile_definitions(csgm_cli PRIVATE CSGM_HAVE_RTL_ENGINE=1)
  message(STATUS "csgm: engine 'rtl' linked (csgm_rtl_engine)")
endif()
if(TARGET csgm_hls_engine)
  target_link_libraries(csgm_cli PUBLIC csgm_hls_engine)
  target_compile_definitions(csgm_cli PRIVATE CSGM_HAVE_HLS_ENGINE=1)
  message(STATUS "csgm: engine 'hls' linked (csgm_hls_engine)")
endif()

# `csgm synth` (hls/synth): the synthesis inputs of a configuration
if(TARGET csgm_synth_cli)
  target_link_libraries(csgm_cli PUBLIC csgm_synth_cli)
  target_compile_definitions(csgm_cli PRIVATE CSGM_HAVE_SYNTH=1)
endif()

add_executable(csgm src/main.cpp)
target_link_libraries(csgm PRIVATE csgm_cli)
target_compile_definitions(csgm_cli PRIVATE CSGM_VERSION="${PROJECT_VERSION}")
