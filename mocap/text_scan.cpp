#include "text_scan.h"

#include "io/bounded_file.h"

#include <QFile>

#include <charconv>
#include <cmath>

namespace kg::mocap::scan {

QString located(const QString& file, int line, const QString& message)
{
    if (line > 0)
        return QStringLiteral("%1:%2: %3").arg(file).arg(line).arg(message);
    return QStringLiteral("%1: %2").arg(file, message);
}

std::vector<std::string_view> splitLines(const QByteArray& text)
{
    std::vector<std::string_view> lines;
    const char* data = text.constData();
    const std::size_t n = std::size_t(text.size());
    std::size_t start = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (data[i] == '\n' || data[i] == '\r') {
            lines.emplace_back(data + start, i - start);
            if (data[i] == '\r' && i + 1 < n && data[i + 1] == '\n')
                ++i;
            start = i + 1;
        }
    }
    if (start < n)
        lines.emplace_back(data + start, n - start);
    return lines;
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
    constexpr std::size_t kMax = 40;
    if (token.size() > kMax)
        return QStringLiteral("'%1...'").arg(qs(token.substr(0, kMax)));
    return QStringLiteral("'%1'").arg(qs(token));
}

std::optional<QByteArray> readFile(const QString& path, io::FileKind kind, QString* error)
{
    QByteArray bytes;
    if (!io::readBoundedFile(path, kind, &bytes, error))
        return std::nullopt;
    return bytes;
}

} // namespace kg::mocap::scan
