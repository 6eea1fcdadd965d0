#include "text_scan.h"

#include "io/bounded_file.h"
#include "io/input_bounds.h"

#include <charconv>
#include <cmath>

namespace kg::mocap::scan {

QString located(const QString& file, int line, const QString& message)
{
    if (line > 0)
        return QStringLiteral("%1:%2: %3").arg(file).arg(line).arg(message);
    return QStringLiteral("%1: %2").arg(file, message);
}

void splitTokens(std::string_view line, std::vector<std::string_view>& out, std::string_view extraSeparators)
{
    out.clear();
    auto isSeparator = [&](char c) {
        return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\0'
            || extraSeparators.find(c) != std::string_view::npos;
    };
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSeparator(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !isSeparator(line[i]))
            ++i;
        if (i > start)
            out.push_back(line.substr(start, i - start));
    }
}

std::optional<double> parseDouble(std::string_view token)
{
    if (!token.empty() && token.front() == '+')
        token.remove_prefix(1);
    if (token.empty() || token.front() == '+')
        return std::nullopt;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v, std::chars_format::general);
    if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

std::optional<long long> parseInteger(std::string_view token)
{
    if (!token.empty() && token.front() == '+')
        token.remove_prefix(1);
    if (token.empty() || token.front() == '+')
        return std::nullopt;
    long long v = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size())
        return std::nullopt;
    return v;
}

QString qs(std::string_view s)
{
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

QString quoted(std::string_view token)
{
    if (token.empty())
        return QStringLiteral("end of line");
    return QStringLiteral("'%1'").arg(io::quoteInput(QByteArray::fromRawData(token.data(), qsizetype(token.size()))));
}

QString quotedName(const QString& name)
{
    return QStringLiteral("'%1'").arg(io::quoteInput(name));
}

QString boundText(bool angle, bool radians)
{
    if (angle)
        return QStringLiteral("+-%1 %2").arg(io::kMaxAbsAngleDeg).arg(radians ? QStringLiteral("radians") : QStringLiteral("degrees"));
    return QStringLiteral("+-%1 file units").arg(io::kMaxAbsFileLength);
}

std::optional<QByteArray> readFile(const QString& path, io::FileKind kind, QString* error)
{
    QByteArray bytes;
    if (!io::readBoundedFile(path, kind, &bytes, error))
        return std::nullopt;
    return bytes;
}

} // namespace kg::mocap::scan
