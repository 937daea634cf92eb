// Errors of the perception library: a model, a configuration or an input it cannot use.
#pragma once

#include <stdexcept>

namespace safe_locomotion::perception {

/// What was wrong, in what(): the file, the key or the image and why.
class PerceptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace safe_locomotion::perception
