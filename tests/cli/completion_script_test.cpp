// The generated bash completion (apps/formbench/completion_script.hpp) against what it is made
// from: every command path and option of the CLI as add_commands builds it, and every registered
// true cost, method kind and basis function; and bash accepts it (bash -n). The install tests
// check the generated file the build installs and how it completes (tests/install/completion_test.py).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "completion_script.hpp"
#include "formbench/costs/basis_function.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/methods/method_registry.hpp"

namespace {

std::string words(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " ") + n;
  return out;
}

/// Every (command path, subcommand) of `app`, depth first.
void command_paths(const CLI::App& app, const std::string& path, std::vector<std::pair<std::string, const CLI::App*>>& out) {
  out.emplace_back(path, &app);
  for (const CLI::App* s : app.get_subcommands({}))
    command_paths(*s, path.empty() ? s->get_name() : path + " " + s->get_name(), out);
}

std::string script() {
  CLI::App app{"formbench"};
  app.set_version_flag("--version", "test");
  formbench::cli::Action action;
  formbench::cli::add_commands(app, action);
  return formbench::cli::bash_completion_script(app);
}

}  // namespace

TEST_CASE("the completion names every registered true cost, method kind and basis function", "[completion]") {
  const std::string s = script();
  CHECK(s.find("\n_formbench_true_costs=\"" + words(formbench::true_cost_names()) + "\"\n") != std::string::npos);
  CHECK(s.find("\n_formbench_method_kinds=\"" + words(formbench::method_kind_names()) + "\"\n") != std::string::npos);
  CHECK(s.find("\n_formbench_basis_functions=\"" + words(formbench::basis_function_names()) + "\"\n") !=
        std::string::npos);
  for (const std::string& name : formbench::true_cost_names()) CHECK(s.find(" " + name) != std::string::npos);
  REQUIRE(formbench::method_kind_names().size() >= 4);
  REQUIRE(formbench::basis_function_names().size() >= 6);
}

TEST_CASE("the completion has every command path, subcommand and option of the CLI", "[completion]") {
  const std::string s = script();
  CLI::App app{"formbench"};
  formbench::cli::Action action;
  formbench::cli::add_commands(app, action);
  std::vector<std::pair<std::string, const CLI::App*>> paths;
  command_paths(app, "", paths);
  REQUIRE(paths.size() >= 12);  // the top level, env and its 3, trial, run, merge, tables, compare, ...
  for (const auto& [path, command] : paths) {
    INFO("command path '" << path << "'");
    std::vector<std::string> subcommands;
    for (const CLI::App* c : command->get_subcommands({})) subcommands.push_back(c->get_name());
    if (!subcommands.empty())
      CHECK(s.find("    \"" + path + "\") echo \"" + words(subcommands) + "\" ;;\n") != std::string::npos);
    for (const CLI::Option* o : command->get_options()) {
      if (!o->nonpositional()) continue;
      for (const std::string& l : o->get_lnames()) {
        INFO("option --" << l);
        // In the path's flag list, and, when it takes a value, in a value case of its own.
        const std::size_t flags = s.find("    \"" + path + "\") echo \"", s.find("\n_formbench_flags() {"));
        REQUIRE(flags != std::string::npos);
        const std::size_t list = s.find("echo \"", flags) + 6;
        const std::string offered = " " + s.substr(list, s.find('"', list) - list) + " ";
        CHECK(offered.find(" --" + l + " ") != std::string::npos);
        if (o->get_expected_max() > 0) CHECK(s.find("\"" + path + ":--" + l + "\"") != std::string::npos);
      }
    }
  }
}

TEST_CASE("bash accepts the completion script", "[completion]") {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "formbench-completion-test.bash";
  std::ofstream(file) << script();
  REQUIRE(std::system("command -v bash > /dev/null") == 0);  // bash is what the script is for
  CHECK(std::system(("bash -n '" + file.string() + "'").c_str()) == 0);
  std::filesystem::remove(file);
}
