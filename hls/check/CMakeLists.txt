# Kernel style check (docs/hls.md, "Style check"):
#   csgm_kernel_check     the stage headers and the HLS top compiled after the poison of
#                         kernel_check_prelude.hpp with the flags below: a forbidden construct breaks
#                         the build (the target is part of `all`)
#   HlsKernelStyle.Kernels       kernel_style.py over the kernel sources (label hls)
#   HlsKernelStyle.SelfTest.*    both layers fire on the bad samples of testbench/hls/style_samples
set(CSGM_KERNEL_CHECK_FLAGS -std=c++14 -fno-exceptions -fno-rtti -Werror=vla -Werror=infinite-recursion
    -Wno-unused-label -DCSGM_KERNEL_CHECK=1)
add_library(csgm_kernel_check OBJECT kernel_check.cpp)
target_compile_options(csgm_kernel_check PRIVATE ${CSGM_KERNEL_CHECK_FLAGS})
target_include_directories(csgm_kernel_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(csgm_kernel_check PRIVATE csgm_hls_top)

set(CSGM_KERNEL_STYLE_PY /usr/bin/python3)
if(NOT EXISTS ${CSGM_KERNEL_STYLE_PY})
  set(CSGM_KERNEL_STYLE_PY ${Python3_EXECUTABLE})
endif()
add_test(NAME HlsKernelStyle.Kernels
         COMMAND ${CSGM_KERNEL_STYLE_PY} ${CMAKE_CURRENT_SOURCE_DIR}/kernel_style.py --root ${CMAKE_SOURCE_DIR})
set_tests_properties(HlsKernelStyle.Kernels PROPERTIES LABELS hls TIMEOUT 60)

string(REPLACE ";" " " _kc_flags "${CSGM_KERNEL_CHECK_FLAGS}")
foreach(t CheckerFiresOnBadSamples CheckerPassesTrickySample CompilerFiresOnBadSamples)
  add_test(NAME HlsKernelStyle.SelfTest.${t}
           COMMAND ${CSGM_KERNEL_STYLE_PY} ${CMAKE_SOURCE_DIR}/testbench/hls/test_kernel_style.py
                   --root ${CMAKE_SOURCE_DIR} --cxx ${CMAKE_CXX_COMPILER} --flags "${_kc_flags}"
                   -I ${CMAKE_CURRENT_SOURCE_DIR} -I ${CMAKE_SOURCE_DIR}/model/include -I ${CSGM_GEN_DIR} ${t})
  set_tests_properties(HlsKernelStyle.SelfTest.${t} PROPERTIES LABELS hls TIMEOUT 120)
endforeach()

# The pragma text reaches the tool unexpanded (pragma_text.py): under the vendor headers, with g++
# and with clang++ (label hls).
set(_pt_compilers ${CMAKE_CXX_COMPILER})
if(CSGM_CLANGXX)
  list(APPEND _pt_compilers ${CSGM_CLANGXX})
endif()
foreach(_pt_cxx ${_pt_compilers})
  if(_pt_cxx STREQUAL CMAKE_CXX_COMPILER)
    set(_pt_name HlsPragmaText.NoMacroExpansion)
  else()
    set(_pt_name HlsPragmaText.NoMacroExpansionClang)
  endif()
  if(NOT CSGM_HLS_VENDOR)
    add_test(NAME ${_pt_name} COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: no ap_int.h (set XILINX_HLS or provide ../shared/third_party/hls_ap_types/include)")
    set_tests_properties(${_pt_name} PROPERTIES LABELS hls SKIP_REGULAR_EXPRESSION "SKIPPED")
    continue()
  endif()
  set(_pt_incs -I ${CMAKE_SOURCE_DIR}/model/include -I ${CSGM_GEN_DIR} -I ${CMAKE_SOURCE_DIR}/hls/top)
  foreach(d ${_hls_vendor_dirs})
    list(APPEND _pt_incs -I ${d})
  endforeach()
  add_test(NAME ${_pt_name}
           COMMAND ${CSGM_KERNEL_STYLE_PY} ${CMAKE_CURRENT_SOURCE_DIR}/pragma_text.py --cxx ${_pt_cxx} ${_pt_incs}
                   -D CSGM_HLS_CONFIG=Small ${CMAKE_SOURCE_DIR}/hls/top/csgm_top.cpp)
  set_tests_properties(${_pt_name} PROPERTIES LABELS hls TIMEOUT 120)
endforeach()
if(NOT CSGM_CLANGXX)
  add_test(NAME HlsPragmaText.NoMacroExpansionClang COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: no clang++ (scripts/install_deps.sh installs clang)")
  set_tests_properties(HlsPragmaText.NoMacroExpansionClang PROPERTIES LABELS hls SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()
