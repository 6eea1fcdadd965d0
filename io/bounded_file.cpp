#include "bounded_file.h"

#include <QFile>
#include <QFileInfo>

#include <atomic>

namespace kg::io {
namespace {

constexpr std::int64_t kMiB = 1024 * 1024;
std::atomic<std::int64_t> recordingCap{0};   // 0: not set yet

const char* kindName(FileKind kind)
{
    switch (kind) {
    case FileKind::Graph: return "graph";
    case FileKind::Json: return "JSON";
    case FileKind::Skeleton: return "skeleton";
    case FileKind::Reference: return "reference data";
    case FileKind::Recording: return "recording (take, BVH, AMC, CSV)";
    }
    return "input";
}

} // namespace

std::int64_t capBytes(FileKind kind)
{
    switch (kind) {
    case FileKind::Graph: return 64 * kMiB;
    case FileKind::Json:
    case FileKind::Skeleton:
    case FileKind::Reference: return 16 * kMiB;
    case FileKind::Recording: {
        std::int64_t cap = recordingCap.load(std::memory_order_relaxed);
        if (cap <= 0) {
            bool ok = false;
            const qint64 mb = qEnvironmentVariable("KINEGRAPH_MAX_INPUT_MB").toLongLong(&ok);
            cap = ok && mb > 0 && mb < (std::int64_t(1) << 40) ? mb * kMiB : 1024 * kMiB;
            recordingCap.store(cap, std::memory_order_relaxed);
        }
        return cap;
    }
    }
    return 16 * kMiB;
}

void setRecordingCap(std::int64_t bytes)
{
    if (bytes > 0)
        recordingCap.store(bytes, std::memory_order_relaxed);
}

QString capText(FileKind kind) { return QStringLiteral("%1 MiB").arg(capBytes(kind) / kMiB); }

namespace {

// Why `path`, a symbolic link whose target does not resolve, cannot be read: a loop
// (the chain comes back to a link already seen) or a dangling link (the last target
// does not exist). Empty when `path` is not a symbolic link.
QString brokenLinkReason(const QString& path)
{
    QFileInfo link(path);
    if (!link.isSymLink())
        return {};
    QStringList chain{link.absoluteFilePath()};
    for (int hops = 0; hops < 40 && link.isSymLink(); ++hops) {
        const QString target = link.symLinkTarget();
        if (chain.contains(target))
            return QStringLiteral("is a loop of symbolic links (%1 -> %2): refused").arg(chain.join(QLatin1String(" -> ")), target);
        chain << target;
        link = QFileInfo(target);
    }
    if (link.isSymLink())
        return QStringLiteral("is a chain of more than 40 symbolic links: refused");
    return QStringLiteral("is a symbolic link to %1, which does not exist").arg(chain.last());
}

} // namespace

bool readBoundedFile(const QString& path, FileKind kind, QByteArray* out, QString* error)
{
    auto fail = [&](const QString& why) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    };
    if (path.isEmpty())
        return fail(QStringLiteral("no file name given"));
    const QFileInfo info(path);   // follows symbolic links: a link to /dev/zero is a device
    if (!info.exists()) {
        if (const QString link = brokenLinkReason(path); !link.isEmpty())
            return fail(link);
        return fail(QStringLiteral("cannot open: No such file or directory"));
    }
    if (info.isDir())
        return fail(QStringLiteral("is a folder, not a file"));
    if (!info.isFile())
        return fail(QStringLiteral("not a regular file (a device, FIFO or socket): refused"));
    const std::int64_t cap = capBytes(kind);
    auto tooBig = [&](std::int64_t size) {
        QString why = QStringLiteral("larger than the %1 limit for %2 files (%3 MiB)")
                          .arg(capText(kind), QLatin1String(kindName(kind)))
                          .arg(double(size) / double(kMiB), 0, 'f', 1);
        if (kind == FileKind::Recording)
            why += QStringLiteral("; raise it with --max-input-mb N or KINEGRAPH_MAX_INPUT_MB");
        return fail(why);
    };
    if (info.size() > cap)
        return tooBig(info.size());
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("cannot open: %1").arg(f.errorString()));
    QByteArray bytes = f.read(cap + 1);   // a file growing while read stops at the cap too
    if (bytes.size() > cap)
        return tooBig(bytes.size());
    if (f.error() != QFileDevice::NoError)
        return fail(QStringLiteral("read error: %1").arg(f.errorString()));
    *out = std::move(bytes);
    return true;
}

namespace {

// The quoted text, at most about maxChars shown: an escaped control character counts
// as the four characters it takes ("\x02"), so a line of them cannot make a long
// message. *cut: not all of `text` was shown.
QString quoteShown(const QString& text, int maxChars, bool* cut)
{
    QString q;
    q.reserve(std::min<qsizetype>(text.size(), maxChars) + 24);
    qsizetype i = 0;
    for (; i < text.size() && q.size() < maxChars; ++i) {
        const QChar c = text[i];
        if (c == u'\n')
            q += QLatin1String("\\n");
        else if (c == u'\r')
            q += QLatin1String("\\r");
        else if (c == u'\t')
            q += QLatin1String("\\t");
        else if (c.unicode() < 0x20 || c.unicode() == 0x7f)
            q += QStringLiteral("\\x%1").arg(c.unicode(), 2, 16, QLatin1Char('0'));
        else
            q += c;
    }
    *cut = i < text.size();
    return q;
}

} // namespace

QString quoteInput(const QString& text, int maxChars)
{
    bool cut = false;
    QString q = quoteShown(text, maxChars, &cut);
    if (cut)
        q += QStringLiteral("... (%1 characters)").arg(text.size());
    return q;
}

QString quoteInput(const QByteArray& bytes, int maxChars)
{
    // Decode only what can be shown (plus a little for multi-byte characters); a byte
    // that is not part of valid UTF-8 is shown as \xNN, never echoed raw or as U+FFFD.
    const QByteArray head = bytes.left(qsizetype(maxChars) * 4);
    QString text;
    for (qsizetype i = 0; i < head.size();) {
        const auto lead = static_cast<unsigned char>(head[i]);
        const int length = lead < 0x80 ? 1 : (lead >= 0xc2 && lead <= 0xdf) ? 2 : (lead >= 0xe0 && lead <= 0xef) ? 3
                                                                                 : (lead >= 0xf0 && lead <= 0xf4) ? 4 : 0;
        bool valid = length > 0 && i + length <= head.size();
        for (int k = 1; valid && k < length; ++k)
            valid = (static_cast<unsigned char>(head[i + k]) & 0xc0) == 0x80;
        const QString decoded = valid ? QString::fromUtf8(head.mid(i, length)) : QString();
        if (valid && !decoded.contains(QChar::ReplacementCharacter)) {
            text += decoded;
            i += length;
        } else {
            text += QStringLiteral("\\x%1").arg(lead, 2, 16, QLatin1Char('0'));
            ++i;
        }
    }
    bool cut = false;
    QString q = quoteShown(text, maxChars, &cut);
    if (cut || head.size() < bytes.size())
        q += QStringLiteral("... (%1 bytes)").arg(bytes.size());
    return q;
}

} // namespace kg::io
