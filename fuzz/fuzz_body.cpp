#include "fuzz_target.h"

#include "body/skeleton.h"
#include "graph/json_file.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    QJsonDocument doc;
    QString why;
    if (!kg::parseJson(QByteArray(reinterpret_cast<const char*>(data), qsizetype(size)), &doc, &why) || !doc.isObject())
        return 0;
    kg::body::BodyDimensions dims;
    QString error;
    const bool ok = kg::body::BodyDimensions::fromJson(doc.object(), &dims, &error);
    if (!ok && (error.isEmpty() || error.contains(QLatin1Char('\n')) || error.size() > 600))
        kg::fuzz::broken("a body file was refused without one short line", error);
    if (ok && !(std::isfinite(dims.toolLength) && std::isfinite(dims.upperArm[0]) && std::isfinite(dims.thigh[1])))
        kg::fuzz::broken("a body file was accepted with dimensions that are not finite", {});
    return 0;
}
