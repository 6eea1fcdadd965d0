#include "text_lines.h"

namespace kg::io {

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

std::string_view trimmed(std::string_view line)
{
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r' || c == '\n'; };
    while (!line.empty() && blank(line.front()))
        line.remove_prefix(1);
    while (!line.empty() && blank(line.back()))
        line.remove_suffix(1);
    return line;
}

} // namespace kg::io
