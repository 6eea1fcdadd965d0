// The one JSON reader of every file format (graphs, regression sets, body files, rig
// mappings): a syntax error always reads "not valid JSON: REASON at line L, column C
// (byte B)", so a user can go straight to the place; and a key given twice in one
// object (which JSON parsers resolve silently, the last one winning) is refused, naming
// the key, the object's JSON path and both lines. Thread: any.
#pragma once

#include <QByteArray>
#include <QJsonDocument>
#include <QString>

namespace kg {

// "line L, column C (byte B)" of a byte offset into `text` (lines and columns from 1).
QString textPosition(const QByteArray& text, int offset);

// Parses `json`. On a syntax error returns false and sets *error to
// "not valid JSON: REASON at line L, column C (byte B)"; on a repeated key to
// "duplicate key "K" in $.PATH: line A and line B (...)" (without the file name: the
// caller puts it in front).
bool parseJson(const QByteArray& json, QJsonDocument* out, QString* error);

// Reads and parses the file at `path`. On failure *error names the file:
// "PATH: cannot open: REASON" or "PATH: not valid JSON: ...".
bool readJsonFile(const QString& path, QJsonDocument* out, QString* error);

} // namespace kg
