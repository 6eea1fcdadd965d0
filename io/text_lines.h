// Line splitting shared by the text readers (takes, BVH, ASF, AMC).
//
// A line ends at LF, CRLF or a lone CR (old Mac files, and what a CR-only export
// gives): every reader accepts the three alike, so a CR-only file reads as lines,
// never as one line of the whole file. Line numbers are 1-based (index + 1).
// Thread: pure function; any thread.
#pragma once

#include <QByteArray>

#include <string_view>
#include <vector>

namespace kg::io {

// The lines of `text`, without their ends (views into it: keep `text` alive). A
// final line without an end is kept; a final line end adds no empty line.
std::vector<std::string_view> splitLines(const QByteArray& text);

// `line` without leading and trailing spaces, tabs and other ASCII blanks.
std::string_view trimmed(std::string_view line);

} // namespace kg::io
