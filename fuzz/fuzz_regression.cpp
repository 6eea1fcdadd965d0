#include "fuzz_target.h"

#include "body/regression.h"
#include "graph/json_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    QJsonDocument doc;
    QString why;
    if (!kg::parseJson(QByteArray(reinterpret_cast<const char*>(data), qsizetype(size)), &doc, &why) || !doc.isObject())
        return 0;   // syntax is fuzz_graph's and json_file's; this target fuzzes the set's content
    kg::body::RegressionSet set;
    QString error;
    const bool ok = kg::body::RegressionSet::fromJson(doc.object(), &set, &error);
    if (!ok && (error.isEmpty() || error.contains(QLatin1Char('\n')) || error.size() > 600))
        kg::fuzz::broken("a regression set was refused without one short line", error);
    return 0;
}
