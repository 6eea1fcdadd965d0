// The one way Kinegraph reads an input file: a regular file (not a device, FIFO or
// socket: /dev/zero would grow the process until it aborts, /dev/urandom would never
// end), no bigger than its format's cap, read whole. Every reader of every format
// goes through readBoundedFile, so a special file or an oversized one is refused
// with one line naming the file, never read.
//
// Caps (FileKind): small JSON-like formats have fixed caps far above any real file;
// the recording formats (takes, BVH, AMC, CSV tables) share one cap that a user with
// a long session may raise (kinegraph-cli --max-input-mb, or KINEGRAPH_MAX_INPUT_MB).
// Thread: any; setRecordingCap is meant for main() before work starts.
#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>

namespace kg::io {

enum class FileKind {
    Graph,         // .kgraph: 64 MiB
    Json,          // regression sets, body files, rig mappings: 16 MiB
    Skeleton,      // ASF: 16 MiB
    Reference,     // NIST StRD data: 16 MiB
    Recording,     // takes, BVH, AMC, CSV tables: 1 GiB by default (raisable)
};

std::int64_t capBytes(FileKind kind);
// Sets the recording formats' cap (bytes > 0); KINEGRAPH_MAX_INPUT_MB (MiB) sets it
// at first use when this was not called.
void setRecordingCap(std::int64_t bytes);
QString capText(FileKind kind);   // "1024 MiB"

// Reads `path` whole into *out. False with *error, one line starting "PATH: ":
// "cannot open: REASON", "not a regular file (a device, FIFO or socket)",
// "is a folder", "larger than the N MiB limit for FORMAT files (M MiB)" (with how to
// raise it for recordings), or "read error: REASON".
bool readBoundedFile(const QString& path, FileKind kind, QByteArray* out, QString* error);

// Quotes user input for a message: at most `maxChars` characters (an ellipsis and the
// full length when cut), control characters shown as \n, \r, \t or \xHH.
QString quoteInput(const QString& text, int maxChars = 80);
QString quoteInput(const QByteArray& bytes, int maxChars = 80);

} // namespace kg::io
