// How file parameters are stored, and how they follow a graph saved elsewhere.
//
// The engine resolves a relative file parameter against the graph file's folder
// (GraphDocument::baseDirectory, resolveFilePath in params.h), so a graph and its
// takes can move together: a file inside that folder, or near it, is stored relative
// to it.
//
// Thread: control thread for rebaseFilePaths (it edits the document); the others are
// pure functions of their arguments (QDir/QFileInfo only read paths).
#pragma once

#include "node.h"

#include <QList>
#include <QString>

namespace kg {

class GraphDocument;

// At most this many ".." steps make a path "near" the graph's folder
// (examples/graphs -> ../takes/a.csv, ../../data/b.bvh).
inline constexpr int kMaxRelativeUpSteps = 2;

// `chosen` as a file parameter stores it: relative to `baseDirectory` (forward
// slashes) when inside it or at most kMaxRelativeUpSteps folders above; absolute
// otherwise, and always when `baseDirectory` is empty (a graph not saved yet, where
// a relative path would follow the working directory). Empty stays empty.
QString storedFilePath(const QString& chosen, const QString& baseDirectory);

// The graph is about to live in `newDirectory` (Save As elsewhere): every relative
// file parameter of a registered type must be rewritten so it names the same file
// from there (storedFilePath of what it resolves to now), as Blender's Save As
// remaps relative paths. Absolute, empty and "memory:" paths are left alone; so are
// nodes of unknown types (which of their parameters are files is not known).
struct FilePathRebase {
    NodeId node;
    QString param;
    QString from, to;   // the stored values before and after
};
QList<FilePathRebase> filePathRebases(const GraphDocument& doc, const QString& newDirectory);
// Applies them as raw edits (applySetParam: what the user did stays on the undo
// stack as they typed it). Does not set the base directory.
void applyFilePathRebases(GraphDocument& doc, const QList<FilePathRebase>& rebases);
// The document lives in `newDirectory` from now on: its relative file parameters
// rebased onto it and its base directory set, so what a command then sets relative to
// the new folder (eval --write-graph, calibrate --graph-out) is read from there, and
// saveGraph into that folder rebases nothing more.
void moveToDirectory(GraphDocument& doc, const QString& newDirectory);

} // namespace kg
