// libFuzzer target for the three YAML loaders (scripts/fuzz.sh builds and runs it).
// The first input byte picks the loader, the rest is the file's content:
//   byte % 4 == 0: load_scene            (environments/*.yaml)
//   byte % 4 == 1: load_method_config    (configs/methods/*.yaml)
//   byte % 4 == 2: load_experiment       (configs/*.yaml)
//   byte % 4 == 3: load_experiment of configs/smoke.yaml with the content's lines as --set overrides
// The loaders read files, so the content is written to a file in a private sandbox that mirrors
// the repository layout (configs/, configs/methods/, environments/ copied from the source tree),
// so relative references in an experiment resolve to real scenes and methods.
// InputError is the expected way to refuse an input; anything else escaping (another exception,
// a crash, a sanitizer report, a hang) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "formbench/core/input_error.hpp"
#include "formbench/experiment/experiment_config.hpp"
#include "formbench/methods/method_config.hpp"
#include "formbench/scene/scene_io.hpp"

namespace fs = std::filesystem;

namespace {

struct Sandbox {
  fs::path root;
  fs::path input;  ///< where each input is written: <root>/configs/input.yaml
};

/// FORMBENCH_FUZZ_SANDBOX (scripts/fuzz.sh sets it and removes it afterwards, also after a
/// crash), else tmpfs so that no input is written to disk.
fs::path sandbox_base() {
  if (const char* dir = std::getenv("FORMBENCH_FUZZ_SANDBOX"); dir && *dir) return dir;
  if (fs::is_directory("/dev/shm")) return "/dev/shm";
  return fs::temp_directory_path();
}

const Sandbox& sandbox() {
  static const Sandbox s = [] {
    Sandbox b;
    b.root = sandbox_base() / ("formbench-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(b.root);
    const fs::path source = FORMBENCH_SOURCE_DIR;
    fs::create_directories(b.root / "configs");
    fs::copy(source / "configs/methods", b.root / "configs/methods", fs::copy_options::recursive);
    fs::copy(source / "configs/smoke.yaml", b.root / "configs/smoke.yaml");
    fs::copy(source / "environments", b.root / "environments", fs::copy_options::recursive);
    b.input = b.root / "configs/input.yaml";
    std::atexit([] { fs::remove_all(sandbox().root); });
    return b;
  }();
  return s;
}

void write_input(const fs::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

std::vector<std::string> lines_of(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> lines;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line) && lines.size() < 16;) lines.push_back(line);
  return lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const Sandbox& box = sandbox();
  const int selector = data[0] % 4;
  try {
    if (selector == 3) {
      formbench::load_experiment(box.root / "configs/smoke.yaml", lines_of(data + 1, size - 1));
      return 0;
    }
    write_input(box.input, data + 1, size - 1);
    switch (selector) {
      case 0: formbench::load_scene(box.input); break;
      case 1: formbench::load_method_config(box.input.string()); break;
      case 2: formbench::load_experiment(box.input); break;
    }
  } catch (const formbench::InputError&) {
    // The documented refusal of a bad input (the CLI's exit code 2).
  }
  return 0;
}
