// Where the shared CMU mocap files are (see SOURCES.md in that folder).
//
// Looks in $KINEGRAPH_MOCAP_DIR, then <sourceDir>/../shared/data/mocap (the layout
// of this workspace: the repository beside shared/). Returns the first that holds
// SOURCES.md, as an absolute path, or an empty string.
// Thread: reads the environment and the file system; any thread.
#pragma once

#include <QString>

namespace kg::mocap {

QString sharedMocapDir(const QString& sourceDir);

} // namespace kg::mocap
