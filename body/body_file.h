// Body files: a performer's BodyDimensions as JSON (the keys of BodyDimensions::toJson,
// body/skeleton.h). The one place they are read and written: the performer node,
// `convert`, `eval` and `fit` all come here. Thread: any (no shared state).
#pragma once

#include "skeleton.h"

namespace kg::body {

// Reads `path`. Errors name the file and the place: "PATH: cannot open: ...",
// "PATH: not valid JSON: ... at line L, column C (byte B)", "PATH: $.thigh: ...".
bool loadBodyFile(const QString& path, BodyDimensions* out, QString* error);

// Writes `dims` to `path` atomically (QSaveFile), indented. "PATH: cannot write: ...".
bool saveBodyFile(const QString& path, const BodyDimensions& dims, QString* error);

} // namespace kg::body
