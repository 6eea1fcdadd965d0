#include "fuzz_target.h"

#include "fitting/delimited_table.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    kg::fitting::NumericColumns table;
    QString error;
    const bool ok = kg::fitting::parseNumericColumns(QByteArray(reinterpret_cast<const char*>(data), qsizetype(size)),
                                                     kg::fuzz::kFileName, {QStringLiteral("a"), QStringLiteral("b")}, &table, &error);
    kg::fuzz::checkError(ok, error);
    if (ok && !table.values.allFinite())
        kg::fuzz::broken("a table was accepted with values that are not finite", {});
    return 0;
}
