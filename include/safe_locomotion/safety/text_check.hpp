// The text checks the database uses (common/text_check.hpp), under the safety namespace. ROS-free.
#pragma once

#include "safe_locomotion/common/text_check.hpp"

namespace safe_locomotion::safety {

using safe_locomotion::printableText;
using safe_locomotion::textProblem;

}  // namespace safe_locomotion::safety
