#include <gsbump/core/path.h>

#include <cstdio>
#include <cstdlib>

namespace gsb {
namespace {

constexpr std::array<Path, kMethods.size()> idsOf() {
  std::array<Path, kMethods.size()> ids{};
  for (std::size_t i = 0; i < kMethods.size(); ++i) ids[i] = kMethods[i].id;
  return ids;
}
constexpr std::array<Path, kMethods.size()> kIds = idsOf();

}  // namespace

void unsupportedCombination(std::string_view what) {
  std::fprintf(stderr, "gsbump: internal error: %.*s\n", int(what.size()), what.data());
  std::abort();
}

std::string_view pathName(Path p) { return method(p).name; }

std::optional<Path> parsePath(std::string_view name) {
  for (const Method& m : kMethods)
    if (m.name == name) return m.id;
  return std::nullopt;
}

std::span<const Path> allPaths() { return kIds; }

std::string methodList(Command command) {
  std::string s;
  for (const Method& m : kMethods)
    if (m.available & command) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

std::string methodHelp(Command command) {
  std::string s;
  for (const Method& m : kMethods) {
    if (!(m.available & command)) continue;
    std::string name(m.name);
    name.resize(std::max<std::size_t>(name.size() + 1, 12), ' ');
    s += "  " + name + std::string(m.summary) + "\n";
  }
  return s;
}

MethodLookup findMethod(std::string_view name, Command command, std::string_view option, std::string_view noun) {
  const std::optional<Path> p = parsePath(name);
  if (p && (method(*p).available & command)) return {p, ""};
  const std::string quoted = std::string(noun) + " '" + std::string(name) + "'";
  const std::string what = p ? quoted + " is not offered by this command" : "unknown " + quoted;
  return {std::nullopt, std::string(option) + ": " + what + " (known: " + methodList(command) + ")"};
}

}  // namespace gsb
