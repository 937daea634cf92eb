// Text that goes into a stored record or a status message: well-formed UTF-8 without control
// characters. ROS-free. SQLite's length() and every C string stop at a NUL, and a Python ROS client
// fails to decode a message holding a byte that is not UTF-8, so such text is refused on input (labels,
// names) and escaped on output (a status message that quotes a request or a file).
#pragma once

#include <string>

namespace safe_locomotion {

/// Empty when `text` is well-formed UTF-8 (shortest forms, no surrogates, at most U+10FFFF) without
/// control characters (U+0000-U+001F, U+007F); else the reason, naming the byte offset.
std::string textProblem(const std::string& text);

/// `text` with every byte outside a well-formed UTF-8 sequence, and every control character,
/// written as "\xNN": safe to put into a status message whatever a request held.
std::string printableText(const std::string& text);

}  // namespace safe_locomotion
