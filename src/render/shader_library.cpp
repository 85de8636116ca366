#include "render/shader_library.h"

#include <algorithm>
#include <sstream>

namespace gsb {

Result<std::string> shaderSource(std::string_view name) {
  for (int i = 0; i < kEmbeddedShaderCount; ++i)
    if (name == kEmbeddedShaders[i].name) return std::string(kEmbeddedShaders[i].source);
  return makeError(ErrorCode::kInternal, "shader file '" + std::string(name) + "' is not in shaders/");
}

namespace {

Status expand(std::string_view file, std::vector<std::string>& seen, std::string& out) {
  if (std::find(seen.begin(), seen.end(), file) != seen.end()) return Status::ok();
  seen.emplace_back(file);
  Result<std::string> src = shaderSource(file);
  if (!src.isOk()) return src.status();
  std::istringstream in(src.value());
  std::string line;
  int lineNo = 0;
  const int fileIndex = int(seen.size());  // #line's source-string number identifies the file
  out += "#line 1 " + std::to_string(fileIndex) + "\n";
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string_view key = "#include \"";
    if (line.rfind(key, 0) == 0) {
      const std::size_t end = line.find('"', key.size());
      if (end == std::string::npos)
        return makeError(ErrorCode::kInternal, std::string(file) + ":" + std::to_string(lineNo) + ": malformed #include");
      if (Status st = expand(line.substr(key.size(), end - key.size()), seen, out); !st) return st;
      out += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(fileIndex) + "\n";
      continue;
    }
    out += line + "\n";
  }
  return Status::ok();
}

}  // namespace

Result<StageSource> assembleStage(std::string_view entryFile, const std::vector<std::string>& defines) {
  StageSource s;
  s.strings.push_back("#version 450 core\n");
  std::string defs;
  for (const std::string& d : defines) defs += "#define " + d + "\n";
  s.strings.push_back(defs);
  std::string body;
  if (Status st = expand(entryFile, s.files, body); !st) return st;
  s.strings.push_back(body);
  return s;
}

std::string StageSource::joined() const {
  std::string all;
  for (const std::string& x : strings) all += x;
  return all;
}

}  // namespace gsb
