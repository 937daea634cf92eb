// Result of a core-library operation that can fail on bad input or storage: a code and a sentence.
#pragma once

#include <string>
#include <utility>

namespace safe_locomotion::safety {

/// Codes map one-to-one onto safe_locomotion/Status constants of the same name.
enum class OutcomeCode {
  kOk,
  kInvalidArgument,
  kNotFound,
  kStorageError,
  kConfirmationRequired,
};

struct Outcome {
  OutcomeCode code{OutcomeCode::kOk};
  std::string message;

  static Outcome ok(std::string message = "ok") { return {OutcomeCode::kOk, std::move(message)}; }
  static Outcome error(OutcomeCode code, std::string message) { return {code, std::move(message)}; }
  bool isOk() const { return code == OutcomeCode::kOk; }
  explicit operator bool() const { return isOk(); }
};

}  // namespace safe_locomotion::safety
