// Body files: a performer's BodyDimensions as JSON (the keys of BodyDimensions::toJson,
// body/skeleton.h). The one place they are read and written: the performer node,
// `convert`, `eval` and `fit` all come here. Thread: any (no shared state).
#pragma once

#include "skeleton.h"

namespace kg::body {

// Reads `path`: a JSON object with every key toJson writes (no defaults are taken
// for a missing key, and an unknown key is refused: a typo is not a default), each in
// its plausible range (body_bounds.h). Errors name the file and the place:
// "PATH: cannot open: ...", "PATH: not valid JSON: ... at line L, column C (byte B)",
// "PATH: $.thigh: missing (...)", "PATH: $.upper_arm[0]: 1e+308 m is outside ...".
bool loadBodyFile(const QString& path, BodyDimensions* out, QString* error);

// Writes `dims` to `path` atomically (QSaveFile), indented. "PATH: cannot write: ...".
bool saveBodyFile(const QString& path, const BodyDimensions& dims, QString* error);

} // namespace kg::body
