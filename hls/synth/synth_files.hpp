// File helpers of `csgm synth` shared by its writers (synth_writer.cpp, ip_writer.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace csgm::synth {

/// The whole file into out; false if it cannot be read.
bool read_file(const std::filesystem::path& p, std::string& out);

/// The files of the source list rtl_dir/list (an rtl/*.f: one path per line, relative to rtl_dir
/// or absolute, `//` comments), in order, canonical.  Returns "" or what went wrong (the list
/// unreadable, a listed file missing).
std::string read_source_list(const std::filesystem::path& rtl_dir, const std::string& list,
                             std::vector<std::filesystem::path>& files);

}  // namespace csgm::synth
