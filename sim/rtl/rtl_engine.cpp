// Registration of the "rtl" engine kind (one factory per configuration of CSGM_RTL_CONFIGS).
#include "rtl_engine.hpp"

#include <mutex>

#include "csgm_params.hpp"
#include "rtl_engine_configs.hpp"

namespace csgm {

#define CSGM_DECLARE_RTL_FACTORY(C) std::unique_ptr<Engine> make_rtl_engine_##C();
CSGM_RTL_FOR_EACH_CONFIG(CSGM_DECLARE_RTL_FACTORY)
#undef CSGM_DECLARE_RTL_FACTORY

namespace {
std::unique_ptr<Engine> make_rtl_engine(const std::string& name) {
#define CSGM_TRY_RTL_FACTORY(C) \
  if (name == params::C::Name) return make_rtl_engine_##C();
  CSGM_RTL_FOR_EACH_CONFIG(CSGM_TRY_RTL_FACTORY)
#undef CSGM_TRY_RTL_FACTORY
  return nullptr;
}
}  // namespace

void register_rtl_engine() {
  static std::once_flag once;
  std::call_once(once, [] {
    register_engine("rtl", [](const std::string& config_name) { return make_rtl_engine(config_name); });
  });
}

std::string rtl_engine_configs() {
  std::string s;
#define CSGM_APPEND_RTL_NAME(C) s += (s.empty() ? "" : ", ") + std::string(params::C::Name);
  CSGM_RTL_FOR_EACH_CONFIG(CSGM_APPEND_RTL_NAME)
#undef CSGM_APPEND_RTL_NAME
  return s;
}

}  // namespace csgm
