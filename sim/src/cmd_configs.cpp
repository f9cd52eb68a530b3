// csgm configs: the built configurations (structural values, memory, defaults) and engines.
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cmd_options.hpp"
#include "csgm/engine.hpp"
#include "csgm/runtime.hpp"

namespace csgm::sim {

int cmd_configs(bool memory, const std::string& json_path) {
  if (memory) {
    // on-chip buffer memory from the parameters at each configuration's largest frame (kbit)
    std::printf("%-10s %10s %5s %8s %8s %8s %8s %8s %9s %11s %7s\n", "config", "max size", "disp", "census", "paths",
                "stripes", "stripe", "other", "total", "whole-frame", "ratio");
    for (const auto& c : all_configs()) {
      const MemoryBits m = memory_bits(c);
      const std::string size = std::to_string(c.max_width) + "x" + std::to_string(c.max_height);
      const std::string stripes =
          c.full_frame_stripes ? "full" : std::to_string(c.stripe_rows) + "+" + std::to_string(c.stripe_overlap);
      const double k = 1024.0;
      std::printf("%-10s %10s %5d %8.0f %8.0f %8s %8.0f %8.0f %9.0f %11.0f %7.3f\n", c.name.c_str(), size.c_str(),
                  c.max_disp, m.census_lines / k, m.path_lines / k, stripes.c_str(), m.stripe_buffer / k,
                  (m.reorder + m.post + m.p2_table + m.wta_beats) / k, m.total() / k, m.whole_frame_cost_volume / k,
                  static_cast<double>(m.stripe_buffer) / static_cast<double>(m.whole_frame_cost_volume));
    }
    std::printf("kbit = 1024 bits; census = census line buffers, paths = path line buffers, other = reorder + fill "
                "+ median + P2 table (+ folded WTA beats);\nwhole-frame = the stripe buffer of full-frame SGM (H rows); ratio = stripe "
                "buffer / whole-frame (docs/architecture.md)\n");
  } else {
    std::printf("%-10s %10s %6s %5s %7s %-8s %6s %8s  %s\n", "config", "max size", "disp", "step", "census", "pattern",
                "paths", "stripes", "description");
    for (const auto& c : all_configs()) {
      const std::string size = std::to_string(c.max_width) + "x" + std::to_string(c.max_height);
      const std::string census = std::to_string(c.census_w) + "x" + std::to_string(c.census_h);
      const std::string stripes =
          c.full_frame_stripes ? "full" : std::to_string(c.stripe_rows) + "+" + std::to_string(c.stripe_overlap);
      std::printf("%-10s %10s %6d %5d %7s %-8s %6d %8s  %s\n", c.name.c_str(), size.c_str(), c.max_disp, c.disp_step,
                  census.c_str(), c.census_pattern.c_str(), c.num_paths, stripes.c_str(), c.description.c_str());
    }
    std::printf("engines built: %s\n", join(engine_kinds()).c_str());
  }
  if (!json_path.empty()) {
    nlohmann::json j;
    j["tool"] = "csgm configs";
    j["engines"] = engine_kinds();
    for (const auto& c : all_configs()) {
      const MemoryBits m = memory_bits(c);
      nlohmann::json e;
      e["description"] = c.description;
      e["max_width"] = c.max_width;
      e["max_height"] = c.max_height;
      e["max_disp"] = c.max_disp;
      e["disp_step"] = c.disp_step;
      e["census"] = std::to_string(c.census_w) + "x" + std::to_string(c.census_h);
      e["census_pattern"] = c.census_pattern;
      e["census_bits"] = c.census_bits;
      e["cost"] = c.cost;
      e["cost_bits"] = c.cost_bits;
      e["paths"] = c.num_paths;
      e["stripe_rows"] = c.stripe_rows;
      e["full_frame_stripes"] = c.full_frame_stripes;
      e["stripe_overlap"] = c.stripe_overlap;
      e["stripe_buf_rows"] = c.stripe_buf_rows;
      e["path_cost_bits"] = c.path_cost_bits;
      e["p2_max"] = c.p2_max;
      e["fwd_cost_bits"] = c.fwd_cost_bits;
      e["fwd_bits"] = c.fwd_bits;
      e["fwd_shift"] = c.fwd_shift;
      e["lanes"] = c.lanes;              // lane folding: disparities per cycle of the RTL
      e["lane_groups"] = c.lane_groups;  // cycles per pixel
      e["agg_cost_bits"] = c.agg_cost_bits;
      e["min_disp_limit"] = c.min_disp_limit;
      e["memory_bits"] = {{"census_lines", m.census_lines}, {"path_lines", m.path_lines},
                          {"stripe_buffer", m.stripe_buffer}, {"reorder", m.reorder},
                          {"post", m.post}, {"p2_table", m.p2_table}, {"wta_beats", m.wta_beats},
                          {"total", m.total()},
                          {"whole_frame_stripe_buffer", m.whole_frame_cost_volume}};
      nlohmann::json d;
      for (const auto& k : runtime_keys())
        if (k != "width" && k != "height") d[k] = get_value(c.defaults, k);
      e["defaults"] = d;
      j["configs"][c.name] = e;
    }
    std::ofstream f(json_path);
    f << j.dump(1) << "\n";
    if (!f) {
      std::cerr << "csgm configs: cannot write " << json_path << std::endl;
      return kExitInput;
    }
  }
  return kExitOk;
}

Subcommand add_configs(CLI::App& app) {
  struct Opts {
    bool memory = false;
    std::string json;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* s = app.add_subcommand("configs", "List the built configurations and engines");
  s->add_flag("-m,--memory", o->memory, "Show the on-chip buffer memory of each configuration instead");
  s->add_option("--json", o->json, "Write every configuration (structural values, widths, memory, defaults) as JSON")
      ->type_name("FILE");
  return {s, [o] { return cmd_configs(o->memory, o->json); }};
}

}  // namespace csgm::sim
