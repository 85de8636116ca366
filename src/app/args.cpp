#include "app/args.h"

#include <charconv>
#include <cmath>

namespace gsb {

namespace {

std::string commandLabel(const CommandSpec& spec) { return *spec.name ? std::string(spec.name) : std::string("the main job"); }

std::string helpHint(const CommandSpec& spec) {
  return *spec.name ? " (see gsbump help " + std::string(spec.name) + ")" : " (see gsbump help)";
}

const OptionSpec* findOption(const CommandSpec& spec, const std::string& name) {
  for (const OptionSpec& o : spec.options)
    if (name == o.name) return &o;
  return nullptr;
}

}  // namespace

Result<Args> parseArgs(int argc, char** argv, int first, const CommandSpec& spec, const std::set<std::string>& known) {
  Args a;
  a.command = spec.name;
  const auto usage = [&](const std::string& what) { return makeError(ErrorCode::kUsage, what + helpHint(spec)); };
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      a.help = true;
      return a;
    }
    if (arg.size() > 1 && arg[0] == '-' && arg[1] != '-') return usage("unknown option '" + arg + "' for '" + commandLabel(spec) + "'");
    if (arg.rfind("--", 0) != 0) {
      if (!spec.positional || (a.positional && !spec.positionalMany))
        return usage("unexpected argument '" + arg + "' for '" + commandLabel(spec) + "' (options start with --)");
      if (!a.positional) a.positional = arg;
      a.positionals.push_back(arg);
      continue;
    }
    std::string key = arg.substr(2), value;
    bool inlineValue = false;
    if (auto eq = key.find('='); eq != std::string::npos) value = key.substr(eq + 1), key = key.substr(0, eq), inlineValue = true;
    const OptionSpec* o = findOption(spec, key);
    if (!o && known.count(key)) return usage("--" + key + " does not apply to '" + commandLabel(spec) + "'");
    if (!o) return usage("unknown option '--" + key + "' for '" + commandLabel(spec) + "'");
    if (!o->arg) {
      if (inlineValue) return usage("--" + key + " takes no value");
      a.flags.insert(key);
      continue;
    }
    if (!inlineValue) {
      if (i + 1 >= argc) return usage("--" + key + " needs a value (" + o->arg + ")");
      value = argv[++i];
    }
    if (a.values.count(key)) return usage("--" + key + " given twice");
    a.values[key] = value;
  }
  return a;
}

namespace {

std::optional<long> parseLong(const std::string& s) {
  long v = 0;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || s.empty()) return std::nullopt;
  return v;
}

Result<glm::ivec2> parsePair(const std::string& option, const std::string& text, char sep, int limit, const char* shape) {
  const auto at = text.find(sep);
  const auto bad = [&](const std::string& why) {
    return makeError(ErrorCode::kUsage, "--" + option + ": '" + text + "' " + why + " (expected " + shape + ")");
  };
  if (at == std::string::npos) return bad("is malformed");
  const auto a = parseLong(text.substr(0, at)), b = parseLong(text.substr(at + 1));
  if (!a || !b) return bad("is malformed");
  if (*a < 1 || *b < 1) return bad("must be positive");
  if (*a > limit || *b > limit) return bad("exceeds the limit of " + std::to_string(limit));
  return glm::ivec2(int(*a), int(*b));
}

}  // namespace

Result<glm::ivec2> parseSize(const std::string& option, const std::string& text, int limit) {
  return parsePair(option, text, 'x', limit, "WxH, e.g. 512x512");
}

Result<glm::ivec2> parseIntPair(const std::string& option, const std::string& text, int limit) {
  return parsePair(option, text, ',', limit, "S,T, e.g. 64,32");
}

Result<int> parseCount(const std::string& option, const std::string& text, int limit) {
  const auto v = parseLong(text);
  if (!v || *v < 1 || *v > limit)
    return makeError(ErrorCode::kUsage, "--" + option + ": '" + text + "' must be an integer in 1.." + std::to_string(limit));
  return int(*v);
}

Result<float> parseFloat(const std::string& option, const std::string& text) {
  float v = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end || text.empty() || !std::isfinite(v))
    return makeError(ErrorCode::kUsage, "--" + option + ": '" + text + "' is not a finite number");
  return v;
}

Result<double> parseDouble(const std::string& option, const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end || text.empty() || !std::isfinite(v))
    return makeError(ErrorCode::kUsage, "--" + option + ": '" + text + "' is not a finite number");
  return v;
}

Result<glm::vec3> parseFloatTriple(const std::string& option, const std::string& text) {
  const auto bad = [&] {
    return makeError(ErrorCode::kUsage, "--" + option + ": '" + text + "' is malformed (expected three finite numbers X,Y,Z)");
  };
  glm::vec3 v(0.0f);
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = i < 2 ? text.find(',', start) : text.size();
    if (end == std::string::npos) return bad();
    const std::string part = text.substr(start, end - start);
    float x = 0;
    auto [p, ec] = std::from_chars(part.data(), part.data() + part.size(), x);
    if (ec != std::errc() || p != part.data() + part.size() || part.empty() || !std::isfinite(x)) return bad();
    v[i] = x;
    start = end + 1;
  }
  return v;
}

}  // namespace gsb
