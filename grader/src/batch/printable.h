// Text from outside (a student id, an archive entry's name) shown in a message,
// a progress line or a CSV field: control characters and bytes that are not
// UTF-8 become visible escapes, so the text cannot move the cursor, end a
// line, or pretend to be another line of the grader's output.
#pragma once

#include <string>
#include <string_view>

namespace shadelab::grader::detail {

// \n \r \t as themselves, other bytes below 0x20, DEL and invalid UTF-8 as
// \xNN, C1 controls and bidirectional overrides (U+202A..E, U+2066..9) as
// \u{XXXX}, and a backslash as \\ (so the escaped form is unambiguous).
// Printable text is returned unchanged but for backslashes.
std::string printable(std::string_view text);

// The first reason `text` would be escaped by printable() other than a
// backslash ("a line feed (\n)", "the byte \xff, which is not UTF-8"), or "".
std::string unprintableReason(std::string_view text);

}  // namespace shadelab::grader::detail
