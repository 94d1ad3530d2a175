#pragma once
// MachineInfo: what a benchmark figure depends on besides the code, recorded beside it: the CPU
// (model name from /proc/cpuinfo), how many cores the process may use, the compiler, build type
// and flags formbench_bench was built with, the kernel, and the 1-minute load average at the
// start (a shared machine slows every figure down).
#include <nlohmann/json.hpp>
#include <string>

namespace formbench {

struct MachineInfo {
  std::string cpu_model;       ///< "model name" of /proc/cpuinfo ("unknown" when absent)
  int logical_cores = 0;       ///< std::thread::hardware_concurrency()
  std::string compiler;        ///< CMake's compiler id and version
  std::string build_type;      ///< CMAKE_BUILD_TYPE of this build
  std::string cxx_flags;       ///< flags of that build type
  std::string kernel;          ///< uname -sr
  std::string host;
  double load_average_1min = -1.0;  ///< -1 when unknown
  bool allocation_counter = false;  ///< the counting allocator is linked (allocation_counter.hpp)
  std::string formbench_version;
  std::string git_commit;
  /// The JSON fields (written by FieldWriter, formbench/core/fields.hpp).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("cpu_model", cpu_model);
    a.field("logical_cores", logical_cores);
    a.field("compiler", compiler);
    a.field("build_type", build_type);
    a.field("cxx_flags", cxx_flags);
    a.field("kernel", kernel);
    a.field("host", host);
    a.field("load_average_1min", load_average_1min);
    a.field("allocation_counter", allocation_counter);
    a.field("formbench_version", formbench_version);
    a.field("git_commit", git_commit);
  }
};

MachineInfo machine_info();
nlohmann::json to_json(const MachineInfo& info);

/// The first "model name" value of a /proc/cpuinfo text, or "unknown".
std::string cpu_model_from_cpuinfo(const std::string& cpuinfo);

}  // namespace formbench
