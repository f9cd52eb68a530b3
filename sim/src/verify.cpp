// Engine vs model on every pixel (verify.hpp).
#include "csgm/sim/verify.hpp"

#include <iostream>
#include <mutex>
#include <sstream>

namespace csgm::sim {

namespace {

const char* const kOutputNames[3] = {"final word", "unfilled word", "confidence"};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

EngineResultHook& hook_storage() {
  static EngineResultHook h;
  return h;
}

std::string number(double v) {
  std::ostringstream os;
  if (v == static_cast<double>(static_cast<long long>(v)))
    os << static_cast<long long>(v);
  else
    os << v;
  return os.str();
}

}  // namespace

Verification compare_with_model(const std::string& engine_kind, const FrameResult& e, const FrameResult& m, int width,
                                int height) {
  Verification v;
  v.checked = true;
  v.engine = engine_kind;
  const size_t n = static_cast<size_t>(width) * height;
  v.pixels = static_cast<long>(n);
  v.model_ms = m.total_ms;
  for (int i = 0; i < kNumModelStages; ++i) v.model_stage_ms[i] = m.stage_ms[i];
  const std::vector<uint16_t>* ev[3] = {&e.disp, &e.unfilled, &e.conf};
  const std::vector<uint16_t>* mv[3] = {&m.disp, &m.unfilled, &m.conf};
  for (int k = 0; k < 3; ++k)
    if (ev[k]->size() != n || mv[k]->size() != n)
      throw std::logic_error(std::string("verification: the ") + kOutputNames[k] + " map is not " + std::to_string(width) +
                             "x" + std::to_string(height));
  for (size_t i = 0; i < n; ++i) {
    bool any = false;
    for (int k = 0; k < 3; ++k) {
      const int a = (*ev[k])[i], b = (*mv[k])[i];
      if (a == b) continue;
      any = true;
      ++v.mismatches;
      ++v.per_output[k];
      if (v.first.size() < Verification::kKept)
        v.first.push_back({static_cast<int>(i % width), static_cast<int>(i / width), kOutputNames[k], a, b});
    }
    v.pixels_differing += any;
  }
  for (const auto& [k, val] : e.stats)
    if (ends_with(k, "_errors") && val != 0) v.core_errors.emplace_back(k, val);
  if (e.framing_errors != 0) v.core_errors.emplace_back("framing_errors", e.framing_errors);
  return v;
}

std::vector<std::string> verification_messages(const Verification& v, const std::string& pair, size_t max_listed) {
  std::vector<std::string> out;
  if (!v.checked || v.ok()) return out;
  const std::string where = pair.empty() ? "" : " on pair '" + pair + "'";
  if (v.mismatches != 0) {
    std::ostringstream os;
    os << "engine '" << v.engine << "' differs from the model" << where << ": " << v.mismatches
       << (v.mismatches == 1 ? " word on " : " words on ")
       << v.pixels_differing << " of " << v.pixels << " pixels (final " << v.per_output[0] << ", unfilled "
       << v.per_output[1] << ", confidence " << v.per_output[2] << ")";
    out.push_back(os.str());
    const size_t shown = std::min(max_listed, v.first.size());
    for (size_t i = 0; i < shown; ++i) {
      const Mismatch& mm = v.first[i];
      out.push_back("  x " + std::to_string(mm.x) + ", y " + std::to_string(mm.y) + ", " + mm.output + ": engine " +
                    std::to_string(mm.engine) + ", model " + std::to_string(mm.model));
    }
    if (static_cast<long>(shown) < v.mismatches)
      out.push_back("  ... " + std::to_string(v.mismatches - static_cast<long>(shown)) + " more");
  }
  if (!v.core_errors.empty()) {
    std::string s = "engine '" + v.engine + "' reported core errors" + where + ":";
    for (const auto& [k, val] : v.core_errors) s += " " + k + " = " + number(val);
    out.push_back(s);
  }
  return out;
}

nlohmann::ordered_json verification_json(const Verification& v) {
  nlohmann::ordered_json j;
  j["against"] = "model";
  j["ok"] = v.ok();
  j["pixels"] = v.pixels;
  j["mismatches"] = v.mismatches;
  j["pixels_differing"] = v.pixels_differing;
  j["mismatches_by_output"] = {{"final", v.per_output[0]}, {"unfilled", v.per_output[1]}, {"confidence", v.per_output[2]}};
  nlohmann::ordered_json first = nlohmann::ordered_json::array();
  for (const auto& mm : v.first)
    first.push_back({{"x", mm.x}, {"y", mm.y}, {"output", mm.output}, {"engine", mm.engine}, {"model", mm.model}});
  j["first_mismatches"] = first;
  nlohmann::ordered_json ce = nlohmann::ordered_json::object();
  for (const auto& [k, val] : v.core_errors) ce[k] = val;
  j["core_errors"] = ce;
  j["model_total_ms"] = v.model_ms;
  nlohmann::ordered_json st;
  for (int i = 0; i < kNumModelStages; ++i) st[Engine::stage_name(i)] = v.model_stage_ms[i];
  j["model_stage_ms"] = st;
  return j;
}

void report_verification(const Verification& v, const std::string& pair) {
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  for (const auto& line : verification_messages(v, pair)) std::cerr << "csgm: verification failed: " << line << "\n";
  std::cerr.flush();
}

void set_engine_result_hook(EngineResultHook hook) { hook_storage() = std::move(hook); }
const EngineResultHook& engine_result_hook() { return hook_storage(); }

}  // namespace csgm::sim
