// How the inspector stores a file the user picked. The engine resolves a relative
// file parameter against the graph file's folder (GraphDocument::baseDirectory,
// resolveFilePath in graph/params.h), so a graph and its takes can move together:
// a file inside that folder, or near it, is stored relative to it.
//
// Thread: any (pure functions of their arguments; QDir/QFileInfo only read paths).
#pragma once

#include <QString>

namespace kg::ui {

// At most this many ".." steps make a path "near" the graph's folder
// (examples/graphs -> ../takes/a.csv, ../../data/b.bvh).
inline constexpr int kMaxRelativeUpSteps = 2;

// `chosen` as a file parameter stores it: relative to `baseDirectory` (forward
// slashes) when inside it or at most kMaxRelativeUpSteps folders above; absolute
// otherwise, and always when `baseDirectory` is empty (a graph not saved yet, where
// a relative path would follow the working directory). Empty stays empty.
QString storedFilePath(const QString& chosen, const QString& baseDirectory);

// Where a file dialog for `current` (a stored value) starts: the folder of the file
// it resolves to, else `baseDirectory`, else the working directory.
QString fileDialogStart(const QString& current, const QString& baseDirectory);

} // namespace kg::ui
