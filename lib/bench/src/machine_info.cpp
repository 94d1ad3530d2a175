#include "formbench/bench/machine_info.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/core/fields.hpp"
#include "formbench/experiment/output_folder.hpp"

#ifndef FORMBENCH_BENCH_BUILD_TYPE
#define FORMBENCH_BENCH_BUILD_TYPE "unknown"
#endif
#ifndef FORMBENCH_BENCH_CXX_FLAGS
#define FORMBENCH_BENCH_CXX_FLAGS "unknown"
#endif
#ifndef FORMBENCH_BENCH_COMPILER
#define FORMBENCH_BENCH_COMPILER "unknown"
#endif

namespace formbench {

std::string cpu_model_from_cpuinfo(const std::string& cpuinfo) {
  std::istringstream in(cpuinfo);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const auto start = line.find_first_not_of(" \t", colon + 1);
    if (start == std::string::npos) continue;
    return line.substr(start);
  }
  return "unknown";
}

MachineInfo machine_info() {
  MachineInfo m;
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::stringstream text;
  text << cpuinfo.rdbuf();
  m.cpu_model = cpu_model_from_cpuinfo(text.str());
  m.logical_cores = static_cast<int>(std::thread::hardware_concurrency());
  m.compiler = FORMBENCH_BENCH_COMPILER;
  m.build_type = FORMBENCH_BENCH_BUILD_TYPE;
  m.cxx_flags = FORMBENCH_BENCH_CXX_FLAGS;
  struct utsname u {};
  if (::uname(&u) == 0) m.kernel = std::string(u.sysname) + " " + u.release;
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) == 0) m.host = host;
  double load[1];
  if (::getloadavg(load, 1) == 1) m.load_average_1min = load[0];
  m.allocation_counter = allocation_counter_linked();
  m.formbench_version = formbench_version();
  m.git_commit = formbench_git_commit();
  return m;
}

nlohmann::json to_json(const MachineInfo& m) { return FieldWriter::to_json_fields(m); }

}  // namespace formbench
