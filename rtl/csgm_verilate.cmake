# csgm_verilate(): one Verilated static library per (top module, configuration).  Included by
# rtl/CMakeLists.txt and testbench/rtl/CMakeLists.txt (whichever comes first defines it).
include_guard(GLOBAL)
get_filename_component(_csgm_rtl_dir ${CMAKE_CURRENT_LIST_DIR} ABSOLUTE)
find_package(verilator 5 REQUIRED HINTS $ENV{VERILATOR_ROOT})

# ---- the source list, read once ---------------------------------------------------------------
file(STRINGS ${_csgm_rtl_dir}/csgm_top.f _f_lines)
set(CSGM_RTL_SOURCES "")
foreach(l ${_f_lines})
  string(STRIP "${l}" l)
  if(l STREQUAL "" OR l MATCHES "^//" OR l MATCHES "^#")
    continue()
  endif()
  list(APPEND CSGM_RTL_SOURCES ${_csgm_rtl_dir}/${l})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_csgm_rtl_dir}/csgm_top.f)
file(GLOB CSGM_RTL_WAIVERS ${_csgm_rtl_dir}/lint/*.vlt)
set(CSGM_RTL_SOURCES ${CSGM_RTL_SOURCES} CACHE INTERNAL "RTL sources in csgm_top.f order")
set(CSGM_RTL_WAIVERS ${CSGM_RTL_WAIVERS} CACHE INTERNAL "Verilator waiver files")
set(CSGM_RTL_DIR ${_csgm_rtl_dir} CACHE INTERNAL "rtl/")

# Verilated C++ is large and mostly straight-line: -O2 on the per-cycle code, -O1 on the
# construction/trace code, keeps a 2-core build short without slowing simulation much.
set(CSGM_VL_OPT_FAST -O2 CACHE STRING "C++ optimisation of Verilated per-cycle code")
set(CSGM_VL_OPT_SLOW -O1 CACHE STRING "C++ optimisation of Verilated slow-path code")

# Simulation threads of the Verilated models (--threads N); 1 = single-threaded.  A separate build
# with -DCSGM_VERILATOR_THREADS=2 gives the two-thread figures of docs/rtl.md.
set(CSGM_VERILATOR_THREADS 1 CACHE STRING "Verilator --threads for the Verilated models")
set(_csgm_vl_thread_args "")
if(CSGM_VERILATOR_THREADS GREATER 1)
  # small unit-test tops cannot use the threads: the scheduler says so (UNOPTTHREADS), not an RTL issue
  set(_csgm_vl_thread_args --threads ${CSGM_VERILATOR_THREADS} -Wno-UNOPTTHREADS)
endif()

# Verilator line and toggle coverage in every Verilated model (scripts/coverage.sh, build-cov-rtl):
# the harness's drivers (sim/harness/rtl_driver.hpp) write coverage_*.dat into $CSGM_COVERAGE_DIR.
option(CSGM_RTL_COVERAGE "Verilate with --coverage-line --coverage-toggle (scripts/coverage.sh)" OFF)
set(_csgm_vl_cov_args "")
if(CSGM_RTL_COVERAGE)
  set(_csgm_vl_cov_args --coverage-line --coverage-toggle)
endif()

# csgm_verilate(<top module> <config> [EXTRA_SOURCES f.sv ...])
# Creates the static library csgm_vl_<top>_<config> with the class V<top>_<config> and the
# Verilator runtime; link it into tests and engines.
function(csgm_verilate top cfg)
  cmake_parse_arguments(A "" "" "EXTRA_SOURCES" ${ARGN})
  set(lib csgm_vl_${top}_${cfg})
  if(TARGET ${lib})
    return()
  endif()
  add_library(${lib} STATIC)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # Verilated code triggers the project's -Wextra; it is generated, not ours
  target_compile_options(${lib} PRIVATE -w)
  if(CSGM_SANITIZE)
    # Generated code only: its trace functions read 64-bit values from Verilator's 32-bit-aligned
    # trace buffer (verilated_trace.h) and shift 16-bit array elements, promoted to int, into bit
    # 31 (Vcsgm_top_small__Trace__0.cpp, the P2 table); both by design of Verilator 5.006, so
    # UBSan's alignment and shift-base checks are waived here and stay on everywhere else.
    target_compile_options(${lib} PRIVATE -fno-sanitize=alignment,shift-base)
  endif()
  verilate(${lib}
    SOURCES ${CSGM_RTL_WAIVERS} ${CSGM_GEN_DIR}/${cfg}/csgm_params_pkg.sv ${CSGM_RTL_SOURCES} ${A_EXTRA_SOURCES}
    TOP_MODULE ${top}
    PREFIX V${top}_${cfg}
    TRACE_FST
    DIRECTORY ${CMAKE_BINARY_DIR}/rtl/vl_${top}_${cfg}
    OPT_FAST ${CSGM_VL_OPT_FAST}
    OPT_SLOW ${CSGM_VL_OPT_SLOW}
    OPT_GLOBAL ${CSGM_VL_OPT_FAST}
    VERILATOR_ARGS -Wall --assert --x-assign unique --x-initial unique
                   --output-split 20000 ${_csgm_vl_thread_args} ${_csgm_vl_cov_args})
  target_compile_definitions(${lib} PUBLIC CSGM_VL_THREADS=${CSGM_VERILATOR_THREADS})
  if(CSGM_RTL_COVERAGE)
    target_compile_definitions(${lib} PUBLIC CSGM_VL_COVERAGE=1)
  endif()
  target_include_directories(${lib} PUBLIC ${CMAKE_BINARY_DIR}/rtl/vl_${top}_${cfg})
  # The Verilator runtime (verilated.cpp, verilated_fst_c.cpp, ...) is the same for every model:
  # compile it once, in csgm_verilated_rt, instead of once per library.
  get_target_property(_all ${lib} SOURCES)
  set(_rt "")
  set(_own "")
  foreach(s ${_all})
    if(s MATCHES "^${VERILATOR_ROOT}/include/.*\\.cpp$")
      list(APPEND _rt ${s})
    else()
      list(APPEND _own ${s})
    endif()
  endforeach()
  set_target_properties(${lib} PROPERTIES SOURCES "${_own}")
  if(NOT TARGET csgm_verilated_rt)
    add_library(csgm_verilated_rt STATIC ${_rt})
    set_target_properties(csgm_verilated_rt PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(csgm_verilated_rt PRIVATE -w ${CSGM_VL_OPT_FAST})
    target_include_directories(csgm_verilated_rt PUBLIC ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
    # the models are built with FST tracing (TRACE_FST above): the runtime must agree
    target_compile_definitions(csgm_verilated_rt PRIVATE VM_COVERAGE=$<BOOL:${CSGM_RTL_COVERAGE}> VM_SC=0 VM_TRACE=1 VM_TRACE_VCD=0 VM_TRACE_FST=1)
    target_link_libraries(csgm_verilated_rt PUBLIC Threads::Threads)
    if(CSGM_SANITIZE)
      # Verilator's bundled FST writer (gtkwave/fstapi.c, included by verilated_fst_c.cpp) stores
      # 32-bit words at unaligned addresses and left-shifts negative values on purpose; UBSan's
      # alignment and shift-base checks are waived for that one file of the third-party runtime,
      # every other check stays on.
      set_source_files_properties(${VERILATOR_ROOT}/include/verilated_fst_c.cpp PROPERTIES
                                  COMPILE_OPTIONS -fno-sanitize=alignment,shift-base)
    endif()
    find_package(ZLIB QUIET)
    if(ZLIB_FOUND)
      target_link_libraries(csgm_verilated_rt PUBLIC ZLIB::ZLIB)
    endif()
  endif()
  target_link_libraries(${lib} PUBLIC csgm_verilated_rt)
endfunction()

