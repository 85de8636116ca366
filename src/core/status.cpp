#include <gsbump/core/status.h>

namespace gsb {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kOk: return "ok";
    case ErrorCode::kUsage: return "usage";
    case ErrorCode::kInvalidInput: return "invalid-input";
    case ErrorCode::kNonFinite: return "non-finite";
    case ErrorCode::kIo: return "io";
    case ErrorCode::kContextFailed: return "context-failed";
    case ErrorCode::kShaderFailed: return "shader-failed";
    case ErrorCode::kGlError: return "gl-error";
    case ErrorCode::kInternal: return "internal";
  }
  return "unknown";
}

int exitCodeFor(ErrorCode code) {
  switch (code) {
    case ErrorCode::kOk: return 0;
    case ErrorCode::kUsage:
    case ErrorCode::kInvalidInput:
    case ErrorCode::kNonFinite:
    case ErrorCode::kIo: return 2;
    case ErrorCode::kContextFailed: return 3;
    case ErrorCode::kShaderFailed:
    case ErrorCode::kGlError:
    case ErrorCode::kInternal: return 1;
  }
  return 1;
}

}  // namespace gsb
