#include "device_uri.h"

#include "io/bounded_file.h"

#include <QStringList>
#include <QUrlQuery>

#include <algorithm>
#include <cmath>

namespace kg::devices {
namespace {

bool readSeconds(const QString& value, double* out)
{
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < 0 || v > 60)
        return false;
    *out = v;
    return true;
}

// Applies one query option KEY=VALUE to `u`; empty, or why it cannot.
QString applyOption(const QString& key, const QString& value, DeviceUri& u)
{
    polhemus::SessionConfig& s = u.session;
    bool ok = true;
    if (key == QLatin1String("baud") && u.kind == DeviceUri::Kind::Fastrak) {
        const int b = value.toInt(&ok);
        static const int kBauds[] = {2400, 4800, 9600, 19200, 38400, 57600, 115200};
        ok = ok && std::find(std::begin(kBauds), std::end(kBauds), b) != std::end(kBauds);
        if (!ok)
            return QStringLiteral("baud=%1: the FASTRAK speaks 2400, 4800, 9600, 19200, 38400, 57600 or 115200").arg(io::quoteInput(value, 20));
        u.baud = b;
    } else if (key == QLatin1String("format")) {
        if (value != QLatin1String("binary") && value != QLatin1String("ascii"))
            return QStringLiteral("format=%1: binary or ascii").arg(io::quoteInput(value, 20));
        s.binary = value == QLatin1String("binary");
    } else if (key == QLatin1String("units")) {
        if (value != QLatin1String("cm") && value != QLatin1String("inches"))
            return QStringLiteral("units=%1: cm or inches").arg(io::quoteInput(value, 20));
        s.units = value == QLatin1String("cm") ? polhemus::Units::Centimetres : polhemus::Units::Inches;
    } else if (key == QLatin1String("stations") && u.kind == DeviceUri::Kind::Fastrak) {
        unsigned mask = 0;
        for (const QString& part : value.split(QLatin1Char(','))) {
            const int st = part.toInt(&ok);
            if (!ok || st < 1 || st > polhemus::fastrak::kMaxStations)
                return QStringLiteral("stations=%1: a list of 1..4").arg(io::quoteInput(value, 20));
            mask |= 1u << (st - 1);
        }
        s.stations = mask;
    } else if (key == QLatin1String("hemisphere")) {
        const QStringList parts = value.split(QLatin1Char(','));
        if (parts.size() != 3)
            return QStringLiteral("hemisphere=%1: three integers x,y,z").arg(io::quoteInput(value, 20));
        for (int i = 0; i < 3; ++i) {
            s.hemisphere[size_t(i)] = parts[i].toInt(&ok);
            if (!ok || std::abs(s.hemisphere[size_t(i)]) > 1)
                return QStringLiteral("hemisphere=%1: components -1, 0 or 1").arg(io::quoteInput(value, 20));
        }
    } else if (key == QLatin1String("boresight") || key == QLatin1String("euler")) {
        if (value != QLatin1String("0") && value != QLatin1String("1"))
            return QStringLiteral("%1=%2: 0 or 1").arg(key, io::quoteInput(value, 20));
        (key == QLatin1String("boresight") ? s.boresight : s.euler) = value == QLatin1String("1");
    } else if (key == QLatin1String("gap") || key == QLatin1String("reset") || key == QLatin1String("response")
               || key == QLatin1String("stall") || key == QLatin1String("lost")) {
        double* target = key == QLatin1String("gap")        ? &s.commandGapSeconds
                         : key == QLatin1String("reset")    ? &s.resetSeconds
                         : key == QLatin1String("response") ? &s.responseSeconds
                         : key == QLatin1String("stall")    ? &s.stallSeconds
                                                            : &s.lostSeconds;
        if (!readSeconds(value, target))
            return QStringLiteral("%1=%2: seconds, 0 to 60").arg(key, io::quoteInput(value, 20));
    } else {
        return QStringLiteral("unknown option '%1' (baud, format, units, stations, hemisphere, boresight, euler, gap, reset, response, stall, lost)")
                        .arg(io::quoteInput(key, 30));
    }
    return {};
}

// The URI with every option spelled out: what a device is known by.
QString canonicalText(const QString& scheme, const DeviceUri& u)
{
    const polhemus::SessionConfig& s = u.session;
    return QStringLiteral("%1:%2?baud=%3&format=%4&units=%5&stations=%6&hemisphere=%7,%8,%9")
                      .arg(scheme, u.path)
                      .arg(u.baud)
                      .arg(s.binary ? "binary" : "ascii", s.units == polhemus::Units::Centimetres ? "cm" : "inches")
                      .arg(s.stations)
                      .arg(s.hemisphere[0])
                      .arg(s.hemisphere[1])
                      .arg(s.hemisphere[2])
                  + QStringLiteral("&boresight=%1&euler=%2&gap=%3&reset=%4&response=%5&stall=%6&lost=%7")
                        .arg(int(s.boresight))
                        .arg(int(s.euler))
                        .arg(s.commandGapSeconds)
                        .arg(s.resetSeconds)
                        .arg(s.responseSeconds)
                        .arg(s.stallSeconds)
                        .arg(s.lostSeconds);
}

} // namespace

bool parseDeviceUri(const QString& text, DeviceUri* out, QString* error)
{
    const QString quoted = io::quoteInput(text, 80);
    auto fail = [&](const QString& why) {
        *error = QStringLiteral("source %1: %2").arg(quoted, why);
        return false;
    };
    const int colon = text.indexOf(QLatin1Char(':'));
    if (colon <= 0)
        return fail(QStringLiteral("expected KIND:WHERE (fastrak:/dev/ttyUSB0, liberty:usb, patriot:usb, take:FILE.csv, mocap:FILE.bvh)"));
    const QString scheme = text.left(colon);
    QString rest = text.mid(colon + 1);
    QString query;
    if (const int q = rest.indexOf(QLatin1Char('?')); q >= 0) {
        query = rest.mid(q + 1);
        rest = rest.left(q);
    }
    DeviceUri u;
    if (scheme == QLatin1String("fastrak"))
        u.kind = DeviceUri::Kind::Fastrak;
    else if (scheme == QLatin1String("liberty"))
        u.kind = DeviceUri::Kind::Liberty;
    else if (scheme == QLatin1String("patriot"))
        u.kind = DeviceUri::Kind::Patriot;
    else if (scheme == QLatin1String("take"))
        u.kind = DeviceUri::Kind::Take;
    else if (scheme == QLatin1String("mocap"))
        u.kind = DeviceUri::Kind::Mocap;
    else
        return fail(QStringLiteral("unknown kind '%1' (fastrak, liberty, patriot, take, mocap)").arg(io::quoteInput(scheme, 40)));
    if (rest.isEmpty())
        return fail(QStringLiteral("nothing after '%1:' (%2)")
                        .arg(scheme, u.kind == DeviceUri::Kind::Fastrak ? QStringLiteral("a serial port, e.g. /dev/ttyUSB0")
                                     : u.live()                          ? QStringLiteral("'usb'")
                                                                         : QStringLiteral("a file")));
    if ((u.kind == DeviceUri::Kind::Liberty || u.kind == DeviceUri::Kind::Patriot) && rest != QLatin1String("usb"))
        return fail(QStringLiteral("%1 connects over USB only: write %1:usb").arg(scheme));
    u.path = rest;
    u.session.kind = u.kind == DeviceUri::Kind::Liberty   ? polhemus::DeviceKind::Liberty
                     : u.kind == DeviceUri::Kind::Patriot ? polhemus::DeviceKind::Patriot
                                                          : polhemus::DeviceKind::Fastrak;
    if (!u.live() && !query.isEmpty())
        return fail(QStringLiteral("a %1 source takes no options").arg(scheme));
    const QList<QPair<QString, QString>> items = QUrlQuery(query).queryItems(QUrl::FullyDecoded);
    for (const auto& [key, value] : items)
        if (const QString problem = applyOption(key, value, u); !problem.isEmpty())
            return fail(problem);
    if (u.session.stallSeconds >= u.session.lostSeconds)
        return fail(QStringLiteral("stall (%1 s) must be shorter than lost (%2 s)").arg(u.session.stallSeconds).arg(u.session.lostSeconds));
    u.canonical = canonicalText(scheme, u);
    *out = u;
    return true;
}

} // namespace kg::devices
