// gsbump app: command-line parsing against a command's declared options. Every problem
// is one kUsage Status whose message names the option (or argument) and what was wrong.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <gsbump/core/status.h>

namespace gsb {

// One option of one command: `--name ARG` when `arg` is set (it takes a value), else
// the flag `--name`. `help` is its line in `gsbump help CMD`.
struct OptionSpec {
  const char* name;
  const char* arg;  // the value's placeholder ("WxH", "FILE"), or nullptr for a flag
  const char* help;
};

struct Args;

// One command of the command table (src/app/command_table.cpp): what `gsbump help CMD`
// prints and everything parseArgs accepts for it. `positional` names the one argument
// that is not an option (tangents: "MESH"), or is nullptr where there is none; with
// `positionalMany` any number of them are accepted (compare: more mesh files and folders).
struct CommandSpec {
  const char* name;      // "" for the main job
  const char* synopsis;  // after "gsbump NAME "
  const char* summary;   // what it does, one or more lines
  std::vector<OptionSpec> options;
  int (*run)(const Args&) = nullptr;
  const char* positional = nullptr;
  bool positionalMany = false;
};

struct Args {
  std::string command;                        // the command's name, "" for the main job
  std::map<std::string, std::string> values;  // --key value
  std::set<std::string> flags;                // --flag
  std::optional<std::string> positional;      // CommandSpec::positional, where given (the first)
  std::vector<std::string> positionals;       // every one given, in order (positionalMany)
  bool help = false;                          // -h or --help: print the command's usage

  bool has(const std::string& k) const { return values.count(k) || flags.count(k); }
  std::optional<std::string> get(const std::string& k) const {
    auto it = values.find(k);
    return it == values.end() ? std::nullopt : std::optional<std::string>(it->second);
  }
};

// Parses argv[first..argc) against `spec`. `--key value` and `--key=value` for options
// with a value, `--flag` for flags; -h or --help anywhere stops parsing with `help` set;
// any other word starting with one dash is an unknown option.
// An option another command declares (`known`) is "--X does not apply to 'CMD'"; one
// that no command declares is "unknown option '--X' for 'CMD'"; both name `gsbump help CMD`.
Result<Args> parseArgs(int argc, char** argv, int first, const CommandSpec& spec, const std::set<std::string>& known);

// "WxH" with 1 <= W,H <= limit.
Result<glm::ivec2> parseSize(const std::string& option, const std::string& text, int limit);
// "S,T" with 1 <= S,T <= limit.
Result<glm::ivec2> parseIntPair(const std::string& option, const std::string& text, int limit);
// An integer in 1..limit.
Result<int> parseCount(const std::string& option, const std::string& text, int limit);
Result<float> parseFloat(const std::string& option, const std::string& text);
Result<double> parseDouble(const std::string& option, const std::string& text);
// "X,Y,Z": three finite numbers (--orbit, --light).
Result<glm::vec3> parseFloatTriple(const std::string& option, const std::string& text);

}  // namespace gsb
