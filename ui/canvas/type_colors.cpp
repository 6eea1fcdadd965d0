#include "type_colors.h"

#include <QHash>

namespace kg::ui {
namespace {

struct Entry {
    const char* name;
    QRgb rgb;
};

// Distinct hues at similar lightness, readable on the dark canvas.
constexpr Entry kTypes[] = {
    {"Scalar", 0xffa0a0a0},   {"Vec3", 0xff6cb4ff},          {"Quat", 0xffc38cff},
    {"Transform", 0xffff9a3c}, {"State", 0xffffd84a},        {"TrackerSample", 0xff4fd18b},
    {"Pose", 0xffff5fa2},
};

constexpr Entry kCategories[] = {
    {"Sources", 0xff2f7d4f},   {"Body", 0xff8a3d5c},   {"Math", 0xff3d5a8a},    {"Constants", 0xff555b66},
    {"Time", 0xff7a6a2b},      {"Transform", 0xff8a5a2b}, {"Vector", 0xff2b6f7a}, {"Devices", 0xff2b7a55},
};

QColor hashed(const QString& name, int saturation, int value)
{
    return QColor::fromHsv(int(qHash(name) % 360u), saturation, value);
}

} // namespace

QColor typeColor(const QString& typeName)
{
    for (const Entry& e : kTypes)
        if (typeName == QLatin1String(e.name))
            return QColor::fromRgba(e.rgb);
    return hashed(typeName, 120, 230);
}

QColor categoryColor(const QString& category)
{
    for (const Entry& e : kCategories)
        if (category.compare(QLatin1String(e.name), Qt::CaseInsensitive) == 0)
            return QColor::fromRgba(e.rgb);
    return hashed(category, 110, 130);
}

QList<LegendEntry> typeLegend()
{
    QList<LegendEntry> out;
    for (const Entry& e : kTypes)
        out.append({QString::fromLatin1(e.name), QColor::fromRgba(e.rgb)});
    return out;
}

} // namespace kg::ui
