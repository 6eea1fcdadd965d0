#include "json_file.h"

#include "io/bounded_file.h"

#include <QFile>
#include <QHash>
#include <QJsonArray>
#include <QJsonParseError>

#include <vector>

namespace kg {

namespace {

// Walks text that QJsonDocument has already accepted (so it is well-formed) and finds
// the first object key given twice in one object, which QJsonDocument would resolve
// silently to the last. Keys compare after unescaping ("a" and "\u0061" are one key).
class DuplicateKeyScan {
public:
    explicit DuplicateKeyScan(const QByteArray& text) : text_(text) {}

    // Empty when every object's keys are distinct; else the one-line reason.
    QString run()
    {
        for (pos_ = 0; pos_ < text_.size(); ++pos_) {
            const char c = text_[pos_];
            if (c == '\n') {
                ++line_;
            } else if (c == '"') {
                const int startLine = line_;
                const QString s = readString();
                if (!frames_.empty() && frames_.back().isObject && frames_.back().expectKey) {
                    Frame& f = frames_.back();
                    f.expectKey = false;
                    f.key = s;
                    if (const auto it = f.keyLines.constFind(s); it != f.keyLines.constEnd())
                        return QStringLiteral("duplicate key \"%1\" in %2: line %3 and line %4 (refused: the last would silently win)")
                            .arg(s.left(80), path(), QString::number(*it), QString::number(startLine));
                    f.keyLines.insert(s, startLine);
                }
            } else if (c == '{' || c == '[') {
                frames_.push_back(Frame{c == '{', c == '{', 0, {}, {}});
            } else if (c == '}' || c == ']') {
                if (!frames_.empty())
                    frames_.pop_back();
            } else if (c == ',' && !frames_.empty()) {
                Frame& f = frames_.back();
                if (f.isObject)
                    f.expectKey = true;
                else
                    ++f.index;
            }
        }
        return {};
    }

private:
    struct Frame {
        bool isObject = false;
        bool expectKey = false;
        int index = 0;               // arrays: the element being read
        QString key;                 // objects: the member being read
        QHash<QString, int> keyLines;   // objects: each key's line
    };

    // pos_ at the opening quote; leaves it at the closing one.
    QString readString()
    {
        QByteArray raw;
        for (++pos_; pos_ < text_.size() && text_[pos_] != '"'; ++pos_) {
            raw += text_[pos_];
            if (text_[pos_] == '\\' && pos_ + 1 < text_.size())
                raw += text_[++pos_];
        }
        if (!raw.contains('\\'))
            return QString::fromUtf8(raw);
        // Let Qt unescape it exactly as it did when parsing.
        const QJsonDocument one = QJsonDocument::fromJson("[\"" + raw + "\"]");
        return one.isArray() ? one.array().at(0).toString() : QString::fromUtf8(raw);
    }

    // "$.nodes[2].params": where the object being read sits.
    QString path() const
    {
        QString p = QStringLiteral("$");
        for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
            const Frame& f = frames_[i];
            if (f.isObject)
                p += QLatin1Char('.') + f.key.left(80);
            else
                p += QStringLiteral("[%1]").arg(f.index);
        }
        return p;
    }

    const QByteArray& text_;
    qsizetype pos_ = 0;
    int line_ = 1;
    std::vector<Frame> frames_;
};

} // namespace

QString textPosition(const QByteArray& text, int offset)
{
    int line = 1, column = 1;
    for (int i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return QStringLiteral("line %1, column %2 (byte %3)").arg(line).arg(column).arg(offset);
}

bool parseJson(const QByteArray& json, QJsonDocument* out, QString* error)
{
    QJsonParseError perr;
    *out = QJsonDocument::fromJson(json, &perr);
    if (perr.error == QJsonParseError::NoError) {
        const QString duplicate = DuplicateKeyScan(json).run();
        if (duplicate.isEmpty())
            return true;
        *out = QJsonDocument();
        if (error)
            *error = duplicate;
        return false;
    }
    if (error)
        *error = QStringLiteral("not valid JSON: %1 at %2").arg(perr.errorString(), textPosition(json, perr.offset));
    return false;
}

bool readJsonFile(const QString& path, QJsonDocument* out, QString* error)
{
    QByteArray bytes;
    if (!io::readBoundedFile(path, io::FileKind::Json, &bytes, error))
        return false;
    QString why;
    if (!parseJson(bytes, out, &why)) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    return true;
}

} // namespace kg
