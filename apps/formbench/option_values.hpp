#pragma once
// What an option's value is, as its CLI11 type name: the help shows it (`--out DIR`), and the
// shell completion (completion_script.hpp) offers files, folders or registered names for it from
// that name alone, so an option says what it takes where it is declared.
namespace formbench::cli::value {

inline constexpr const char* kYaml = "YAML";        ///< a YAML file to read (YAML files and folders offered)
inline constexpr const char* kFolder = "DIR";       ///< a folder
inline constexpr const char* kFile = "FILE";        ///< a file to write
inline constexpr const char* kPath = "PATH";        ///< a file or a folder
inline constexpr const char* kTrueCost = "TRUE_COST";  ///< a tabulated true cost (true_cost_names())
inline constexpr const char* kBenchSection = "SECTION";  ///< a section of `formbench bench`
inline constexpr const char* kZeroRule = "RULE";    ///< a zero rule of the tables (ZeroRule)
inline constexpr const char* kSetting = "KEY=VALUE";  ///< a --set override (basis names, method kinds)

}  // namespace formbench::cli::value
