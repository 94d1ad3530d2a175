#pragma once
// What every registry of formbench does with its entries (true costs, method kinds, basis
// functions): add one under a name not taken yet, find one by name, list the names, all in
// registration order. Each registry keeps its entries in its own vector and says which of its
// entry's functions must be set; these templates are the part they share.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace formbench {

/// The entry whose `name` member is `wanted`, or nullptr.
template <class Entry>
const Entry* find_entry(const std::vector<Entry>& entries, std::string Entry::*name, std::string_view wanted) {
  for (const Entry& e : entries)
    if (e.*name == wanted) return &e;
  return nullptr;
}

/// Appends `entry`; std::invalid_argument "a <what> needs a name" or "<what> '<name>' is
/// registered twice".
template <class Entry>
void add_entry(std::vector<Entry>& entries, std::string Entry::*name, Entry entry, std::string_view what) {
  if ((entry.*name).empty()) throw std::invalid_argument("a " + std::string(what) + " needs a name");
  if (find_entry(entries, name, entry.*name))
    throw std::invalid_argument(std::string(what) + " '" + entry.*name + "' is registered twice");
  entries.push_back(std::move(entry));
}

/// add_entry() of an entry whose function member `function` must be set: std::invalid_argument
/// "<what> '<name>' has no <function_name> function" when it is not.
template <class Entry, class Function>
void add_entry(std::vector<Entry>& entries, std::string Entry::*name, Entry entry, std::string_view what,
               Function Entry::*function, std::string_view function_name) {
  if (!(entry.*function))
    throw std::invalid_argument(std::string(what) + " '" + entry.*name + "' has no " + std::string(function_name) +
                                " function");
  add_entry(entries, name, std::move(entry), what);
}

/// The names of the entries for which `keep(entry)` holds, in registration order.
template <class Entry, class Keep>
std::vector<std::string> entry_names(const std::vector<Entry>& entries, std::string Entry::*name, Keep keep) {
  std::vector<std::string> names;
  for (const Entry& e : entries)
    if (keep(e)) names.push_back(e.*name);
  return names;
}

/// The names of all entries, in registration order.
template <class Entry>
std::vector<std::string> entry_names(const std::vector<Entry>& entries, std::string Entry::*name) {
  return entry_names(entries, name, [](const Entry&) { return true; });
}

}  // namespace formbench
