// Where the inspector's file dialogs start. How a picked file is stored
// (storedFilePath: relative to the graph's folder when near it) is the graph
// layer's rule, graph/file_paths.h, shared with Save As's rebasing.
//
// Thread: any (pure functions of their arguments; QDir/QFileInfo only read paths).
#pragma once

#include "graph/file_paths.h"

#include <QString>

namespace kg::ui {

using kg::kMaxRelativeUpSteps;
using kg::storedFilePath;

// Where a file dialog for `current` (a stored value) starts: the folder of the file
// it resolves to, else `baseDirectory`, else the working directory.
QString fileDialogStart(const QString& current, const QString& baseDirectory);

} // namespace kg::ui
