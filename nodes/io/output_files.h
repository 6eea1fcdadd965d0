// The rule every writer node follows before it writes a file (body.bvh_writer,
// io.take_recorder, and any writer later): a graph file, which may come from
// anywhere, never makes Kinegraph replace a file the user did not mean it to.
//
// A writer may write PATH when, at configure time:
//  - PATH does not exist, or is empty (nothing to lose); or
//  - PATH is the writer's own: it carries Kinegraph's header for that format
//    (OutputFormat below); or
//  - the user chose PATH in this session (allowOverwriting: kinegraph-cli's
//    --bvh-out, --record-take, --set NODE.file=..., the editor's file picker or its
//    overwrite question), or allowed every file (--overwrite: allowOverwritingAll).
// Anything else is refused in one line naming the file and what to do, so the
// compile fails naming the node before a frame runs and the file stays byte-identical.
//
// Armed outputs. A writer writes only while the graph's outputs are armed. The CLI
// arms them from the start (the default); the editor disarms them when a graph file
// is opened and arms them when the user presses Play or Record (ui/shell), so opening
// a file, even one played at once, never starts a write. A writer configured while
// disarmed writes nothing and says so as its problem.
//
// Thread: any (a mutex guards the consent list and the armed flag is atomic;
// configure reads them on the compiling thread, the CLI and the GUI write them on
// the control thread).
#pragma once

#include <QString>

#include <optional>

namespace kg::nodes {

enum class OutputFormat {
    // A BVH whose HIERARCHY lists Kinegraph's skeleton: "ROOT waist" and then exactly
    // the joints of body/skeleton.h, in the order body.bvh_writer writes them.
    Bvh,
    // A take whose first line is "# kinegraph-take N" (take/take.h).
    Take,
};

// The user chose `path` this session: a writer may replace it.
void allowOverwriting(const QString& path);
// --overwrite: any existing file may be replaced (off by default).
void allowOverwritingAll(bool allow);
bool overwriteAllowed(const QString& path);
// Forgets every consent (tests; a new CLI run starts with none).
void clearOverwriteConsent();

void setGraphOutputsArmed(bool armed);
bool graphOutputsArmed();
// A writer's problem while disarmed (a static string, for Node::reportProblem).
// Seen while the graph plays by itself (opened and played at once), so it says how.
inline constexpr char kOutputsNotArmed[] =
    "not writing yet: press Play or Record to start this graph's outputs (it was opened or pasted: Stop, then Play)";

// The format a writer node type writes, or nothing for other types: the node types
// this rule covers (body.bvh_writer, io.take_recorder), each with its "file" and
// "enabled" parameters.
std::optional<OutputFormat> writerFormat(const QString& typeName);

// Whether `path` holds a file of `format` that Kinegraph wrote (false when it does
// not exist or cannot be read).
bool isKinegraphFile(const QString& path, OutputFormat format);

// A file sink's configure (the compiling thread, graph/node.h): true when `path` may be
// written; else false with *error, one line starting "file: PATH: ": its folder does
// not exist, is not a folder or is not writable, the path is a folder, or the file
// exists, is not this format's Kinegraph file and the user did not allow replacing it.
bool checkOutputFile(const QString& path, OutputFormat format, QString* error);
// Whether writing `path` would replace a file the user did not allow (exists,
// non-empty, not this format's Kinegraph file, no consent): the question the editor
// asks before it arms the outputs.
bool wouldReplaceForeignFile(const QString& path, OutputFormat format);

} // namespace kg::nodes
