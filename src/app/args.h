// gsbump app: command-line parsing. Every problem is one kUsage Status whose message
// names the option and what was wrong with its value.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.h"

namespace gsb {

struct Args {
  std::string command;                        // first non-option word, or "" for the main job
  std::map<std::string, std::string> values;  // --key value
  std::set<std::string> flags;                // --flag

  bool has(const std::string& k) const { return values.count(k) || flags.count(k); }
  std::optional<std::string> get(const std::string& k) const {
    auto it = values.find(k);
    return it == values.end() ? std::nullopt : std::optional<std::string>(it->second);
  }
};

// `valued` lists the options that take a value, `flags` those that do not; anything
// else is an error.
Result<Args> parseArgs(int argc, char** argv, const std::set<std::string>& valued, const std::set<std::string>& flags);

// "WxH" with 1 <= W,H <= limit.
Result<glm::ivec2> parseSize(const std::string& option, const std::string& text, int limit);
// "S,T" with 1 <= S,T <= limit.
Result<glm::ivec2> parseIntPair(const std::string& option, const std::string& text, int limit);
Result<float> parseFloat(const std::string& option, const std::string& text);
// "X,Y,Z": three finite numbers (--orbit, --light).
Result<glm::vec3> parseFloatTriple(const std::string& option, const std::string& text);

}  // namespace gsb
