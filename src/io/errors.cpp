#include <gsbump/io/errors.h>

namespace gsb::io {

namespace {
constexpr BadInput kAll[] = {
    BadInput::kMissingFile,   BadInput::kNotRegularFile, BadInput::kUnreadable,   BadInput::kUnknownFormat, BadInput::kBadMagic,
    BadInput::kTruncated,     BadInput::kParse,          BadInput::kSchema,       BadInput::kAccessorRange, BadInput::kBufferViewRange,
    BadInput::kBadReference,  BadInput::kIndexRange,     BadInput::kNotTriangles, BadInput::kNonFinite,     BadInput::kAbsurdCount,
    BadInput::kBadTangent,    BadInput::kNoTexcoords,    BadInput::kUnsupported,  BadInput::kImageDecode,   BadInput::kImageEmpty,
    BadInput::kImageTooLarge, BadInput::kEmpty,          BadInput::kEncoding,     BadInput::kJointRange,    BadInput::kBadWeight,
    BadInput::kBadKeyframes,
};
}  // namespace

const char* badInputName(BadInput kind) {
  switch (kind) {
    case BadInput::kMissingFile: return "missing-file";
    case BadInput::kNotRegularFile: return "not-a-file";
    case BadInput::kUnreadable: return "unreadable";
    case BadInput::kUnknownFormat: return "unknown-format";
    case BadInput::kBadMagic: return "bad-magic";
    case BadInput::kTruncated: return "truncated";
    case BadInput::kParse: return "parse";
    case BadInput::kSchema: return "schema";
    case BadInput::kAccessorRange: return "accessor-range";
    case BadInput::kBufferViewRange: return "buffer-view-range";
    case BadInput::kBadReference: return "bad-reference";
    case BadInput::kIndexRange: return "index-range";
    case BadInput::kNotTriangles: return "not-triangles";
    case BadInput::kNonFinite: return "non-finite";
    case BadInput::kAbsurdCount: return "absurd-count";
    case BadInput::kBadTangent: return "bad-tangent";
    case BadInput::kNoTexcoords: return "no-texcoords";
    case BadInput::kUnsupported: return "unsupported";
    case BadInput::kImageDecode: return "image-decode";
    case BadInput::kImageEmpty: return "image-empty";
    case BadInput::kImageTooLarge: return "image-too-large";
    case BadInput::kEmpty: return "empty";
    case BadInput::kEncoding: return "encoding";
    case BadInput::kJointRange: return "joint-range";
    case BadInput::kBadWeight: return "bad-weight";
    case BadInput::kBadKeyframes: return "bad-keyframes";
  }
  return "unknown";
}

ErrorCode badInputCode(BadInput kind) {
  switch (kind) {
    case BadInput::kMissingFile:
    case BadInput::kNotRegularFile:
    case BadInput::kUnreadable: return ErrorCode::kIo;
    case BadInput::kNonFinite: return ErrorCode::kNonFinite;
    default: return ErrorCode::kInvalidInput;
  }
}

Status badInput(const std::string& file, BadInput kind, const std::string& detail) {
  std::string line = file + ": " + badInputName(kind) + ": " + detail;
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';  // one line, whatever a parser put in the detail
  return makeError(badInputCode(kind), std::move(line));
}

const BadInput* allBadInputs(int* count) {
  *count = int(sizeof kAll / sizeof kAll[0]);
  return kAll;
}

bool isBadInput(const Status& st, const std::string& file, BadInput kind) {
  return !st.isOk() && st.message.rfind(file + ": " + badInputName(kind) + ": ", 0) == 0;
}

Status warningAsError(const std::string& file, const std::string& warning) {
  std::string detail = warning;
  if (detail.rfind(file + ": ", 0) == 0) detail.erase(0, file.size() + 2);
  const auto has = [&](const char* s) { return detail.find(s) != std::string::npos; };
  BadInput kind = BadInput::kUnsupported;
  for (BadInput k : kAll)  // a warning that quotes a load error: "... (KIND: detail) ..."
    if (has((std::string("(") + badInputName(k) + ": ").c_str())) return badInput(file, k, detail);
  if (has(" does not exist")) kind = BadInput::kMissingFile;
  else if (has(" is a directory") || has(" is not a regular file")) kind = BadInput::kNotRegularFile;
  else if (has(" point elements")) kind = BadInput::kNotTriangles;
  else if (has(" replaced by face normals")) kind = BadInput::kNonFinite;
  else if (has(" does not decode") || has(" cannot be decoded")) kind = BadInput::kImageDecode;
  return badInput(file, kind, detail);
}

}  // namespace gsb::io
