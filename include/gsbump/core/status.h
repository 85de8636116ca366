// gsbump core: named error codes used at every API boundary.
//
// Every fallible function returns a Status (or a Result<T>). The code says what kind
// of failure it is, the message names what was wrong ("--size: 0x0 is empty"), and
// exitCode() maps it to the process exit status the CLI promises:
//   0 ok, 1 internal/GL failure, 2 usage or input error, 3 no GL context.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace gsb {

enum class ErrorCode {
  kOk = 0,
  kUsage,          // bad command-line argument
  kInvalidInput,   // an input file, mesh or image that cannot be used
  kNonFinite,      // NaN or Inf in an input attribute
  kIo,             // a file could not be read or written
  kContextFailed,  // the requested GL backend could not make a context
  kShaderFailed,   // a shader variant did not compile or link
  kGlError,        // GL reported an error or a high-severity debug message
  kInternal,       // a broken invariant inside gsbump
};

const char* errorCodeName(ErrorCode code);
int exitCodeFor(ErrorCode code);

// [[nodiscard]]: a Status or Result that is dropped is a compiler warning, never a silent
// success (a caller that means to ignore one says so with static_cast<void>).
struct [[nodiscard]] Status {
  ErrorCode code = ErrorCode::kOk;
  std::string message;

  static Status ok() { return {}; }
  bool isOk() const { return code == ErrorCode::kOk; }
  explicit operator bool() const { return isOk(); }
  int exitCode() const { return exitCodeFor(code); }
};

inline Status makeError(ErrorCode code, std::string message) { return Status{code, std::move(message)}; }

// A value or the Status that explains why there is none.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) {}  // NOLINT
  bool isOk() const { return value_.has_value(); }
  const Status& status() const { return status_; }
  T& value() { return *value_; }
  const T& value() const { return *value_; }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace gsb
