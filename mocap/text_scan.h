// Text scanning shared by the BVH, ASF and AMC readers (not a public API).
//
// A file is split into lines (io/text_lines.h: LF, CRLF or a lone CR end a line;
// line numbers are 1-based) and each line into tokens at whitespace and, optionally, at extra
// separator characters (the Acclaim formats treat '(' ')' ',' as whitespace).
// Numbers are parsed strictly: the whole token, decimal or exponent form, an
// optional leading '+' or '-', finite. Errors are located "FILE:LINE: message".
//
// Internally a reader throws ScanError and catches it at its public entry point;
// nothing here escapes the library.
#pragma once

#include "io/bounded_file.h"
#include "io/text_lines.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <string_view>
#include <vector>

namespace kg::mocap::scan {

struct ScanError {
    int line = 0;          // 0: no particular line
    QString message;
};

// "FILE:LINE: message", or "FILE: message" without a line.
QString located(const QString& file, int line, const QString& message);

using io::splitLines;
// The line to blame for "unexpected end of file": the last one (1 for an empty file).
inline int endLine(const std::vector<std::string_view>& lines) { return lines.empty() ? 1 : int(lines.size()); }

// Appends the tokens of `line` to `out` (cleared first).
void splitTokens(std::string_view line, std::vector<std::string_view>& out, std::string_view extraSeparators = {});

std::optional<double> parseDouble(std::string_view token);
std::optional<long long> parseInteger(std::string_view token);

QString qs(std::string_view s);   // UTF-8 bytes -> QString, for messages and names
// A token quoted for a message through io::quoteInput (at most 80 characters, an
// ellipsis and the length when cut, control characters escaped): 'abc', or
// "end of line" for an empty token.
QString quoted(std::string_view token);
// A name taken from the file (a joint or bone), quoted the same way: 'name'.
QString quotedName(const QString& name);

// The bound of io/input_bounds.h a value exceeded, for messages: "+-100000 file
// units" (lengths, positions) or "+-100000 degrees" (angles, `radians` when the
// file's angles are radians: the bound holds the number as written).
QString boundText(bool angle, bool radians = false);

// Reads a whole file; on failure *error names the file and the reason.
// The file through io::readBoundedFile (regular files within the kind's cap).
std::optional<QByteArray> readFile(const QString& path, io::FileKind kind, QString* error);

} // namespace kg::mocap::scan
