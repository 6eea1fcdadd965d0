// Numeric columns from a delimited text table: a spreadsheet export or a probe CSV
// of kinegraph-cli run (graph/probe_csv.h: "frame,time,label..." then numbers).
//
// Format: the first non-empty line is the header. The separator is the one of ',',
// ';' and tab that occurs most often in the header outside quotes (',' on a tie).
// Cells may be double-quoted ("" is a quote inside one); quoted cells cannot span
// lines. Surrounding spaces are ignored; a UTF-8 BOM is skipped; CR LF is read as LF.
// Blank lines are skipped. Numbers use '.' as the decimal point (C locale).
//
// Missing values: an empty cell, "nan", "NaN", "NA" or "-" in a requested column
// makes the row skipped (counted in skippedRows, with the first such line noted);
// other cells of the row are not read. Infinity is an error like any non-number, and
// so is a magnitude above kMaxTableMagnitude: squares and products of such values
// (sums of squares, a polynomial's powers) would overflow or lose every digit.
//
// Thread: pure function, any thread. Failure: false with *error naming the file,
// the line and the column ("data.csv:12:7: column 'ua' (3): 'abc' is not a
// number"; a missing column lists the available ones; a row with a different
// number of cells from the header says both counts).
#pragma once

#include <Eigen/Dense>

#include <QString>
#include <QStringList>

namespace kg::fitting {

inline constexpr double kMaxTableMagnitude = 1e12;

struct NumericColumns {
    QStringList available;          // every header name, in order
    QStringList names;              // the requested ones, in the requested order
    Eigen::MatrixXd values;         // rows kept x requested columns
    int rowsRead = 0;               // data rows in the file
    int skippedRows = 0;            // rows left out for a missing value
    int firstSkippedLine = 0;       // 1-based line of the first skipped row (0: none)
};

bool readNumericColumns(const QString& path, const QStringList& wanted, NumericColumns* out, QString* error);

// The same from text already read (`fileName` names it in errors).
bool parseNumericColumns(const QByteArray& text, const QString& fileName, const QStringList& wanted,
                         NumericColumns* out, QString* error);

} // namespace kg::fitting
