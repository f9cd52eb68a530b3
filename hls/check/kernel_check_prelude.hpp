// Prelude of the CSGM_KERNEL_CHECK translation units (hls/check/kernel_check.cpp and the bad samples
// of testbench/hls/style_samples): the standard and non-kernel headers first, then every
// identifier a kernel must not use is poisoned, so any kernel header included after this one fails
// to compile where it uses one ("attempt to use poisoned ...").  Built with -fno-exceptions
// -fno-rtti -Werror=vla -Werror=infinite-recursion (hls/check/CMakeLists.txt).
#pragma once

#ifndef CSGM_KERNEL_CHECK
#define CSGM_KERNEL_CHECK 1
#endif

// what hw_types.hpp (the C-simulation stream, not kernel code) needs; included before the poison
// so its own use of these names is not flagged.  The kernels' Runtime (runtime_kernel.hpp) comes
// after the poison, with the stage headers.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "csgm_params.hpp"
#include "csgm/hw_types.hpp"

// dynamic memory
#pragma GCC poison new delete malloc calloc realloc free unique_ptr shared_ptr make_unique make_shared
// exceptions, virtual calls, run-time type information
#pragma GCC poison throw try catch virtual typeid dynamic_cast
// floating point
#pragma GCC poison float double
// standard containers and strings
#pragma GCC poison vector map multimap unordered_map unordered_set deque list forward_list string wstring basic_string priority_queue valarray
