#include "scope_palette.h"

#include <array>

namespace kg::ui::scope_palette {

QColor background() { return QColor(0x23, 0x25, 0x2a); }
QColor plotArea() { return QColor(0x1a, 0x1b, 0x1f); }
QColor axis() { return QColor(0x9a, 0x9e, 0xa6); }
QColor grid() { return QColor(0x33, 0x36, 0x3c); }
QColor text() { return QColor(0xdd, 0xdf, 0xe4); }
QColor cursor() { return QColor(0xff, 0xd2, 0x4a); }

QColor trace(int index)
{
    // Distinct on a dark background, the first three (x/y/z, Tx/Ty/Tz) red, green, blue.
    static const std::array<QColor, 10> kTraces = {
        QColor(0xf2, 0x5c, 0x54), QColor(0x6f, 0xd0, 0x6a), QColor(0x4f, 0x9d, 0xf7), QColor(0xf7, 0xb5, 0x38),
        QColor(0xc4, 0x7a, 0xf0), QColor(0x3f, 0xd3, 0xc9), QColor(0xf0, 0x7a, 0xb8), QColor(0xb8, 0xd8, 0x4a),
        QColor(0x9a, 0xa7, 0xff), QColor(0xe0, 0xe0, 0xe0)};
    return kTraces[size_t(index < 0 ? 0 : index) % kTraces.size()];
}

QColor state(int value)
{
    static const std::array<QColor, 6> kStates = {QColor(0x2f, 0x6f, 0x8f), QColor(0xb0, 0x6a, 0x1f),
                                                  QColor(0x7a, 0x4a, 0xa8), QColor(0x3f, 0x8a, 0x4a),
                                                  QColor(0xa8, 0x3f, 0x4f), QColor(0x6a, 0x6a, 0x2a)};
    const std::size_t n = kStates.size();
    return kStates[(std::size_t(value < 0 ? -value : value)) % n];
}

} // namespace kg::ui::scope_palette
