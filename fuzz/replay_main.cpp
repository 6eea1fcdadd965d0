// The fuzz targets without libFuzzer (gcc builds, CI's main build): runs every file
// of a corpus folder, then `count` mutations of them from a fixed seed -- bit flips,
// truncations, deleted and repeated chunks, and inserted tokens that loaders get
// wrong (nan, inf, 1e308, -0, a lone quote or brace, CR, a NUL, a long run) -- through
// LLVMFuzzerTestOneInput. Exit 0 when every input returned (a broken contract
// aborts). Usage: fuzz-replay-FORMAT CORPUS_DIR [COUNT=2000]
#include <QByteArray>
#include <QDir>
#include <QFile>

#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

void run(const QByteArray& bytes) { LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.constData()), std::size_t(bytes.size())); }

QByteArray mutate(QByteArray b, std::mt19937& rng)
{
    static const char* tokens[] = {"nan", "inf", "-inf", "1e308", "-1e308", "1e-300", "0", "-0", "\"", "{", "}", "[", "]",
                                   ",", ":", "\r", "\n", "\t", "null", "true", "\"yes\"", "999999999999999999999"};
    auto pick = [&](std::size_t n) { return n == 0 ? std::size_t(0) : std::size_t(rng() % n); };
    const int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits; ++e) {
        const std::size_t at = pick(std::size_t(b.size()) + 1);
        switch (rng() % 7) {
        case 0: if (!b.isEmpty()) b[qsizetype(pick(std::size_t(b.size())))] ^= char(1u << (rng() % 8)); break;
        case 1: b.truncate(qsizetype(at)); break;
        case 2: b.remove(qsizetype(at), qsizetype(1 + rng() % 64)); break;
        case 3: b.insert(qsizetype(at), b.mid(qsizetype(pick(std::size_t(b.size()))), qsizetype(1 + rng() % 128))); break;
        case 4: b.insert(qsizetype(at), tokens[rng() % (sizeof(tokens) / sizeof(tokens[0]))]); break;
        case 5: b.insert(qsizetype(at), QByteArray(qsizetype(1 + rng() % 5000), "a0 ,\n"[rng() % 5])); break;
        case 6: b.insert(qsizetype(at), '\0'); break;
        }
    }
    return b;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR [COUNT]\n", argv[0]);
        return 2;
    }
    const QDir dir(QString::fromLocal8Bit(argv[1]));
    const long count = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 2000;
    std::vector<QByteArray> corpus;
    for (const QString& name : dir.entryList(QDir::Files, QDir::Name)) {
        QFile f(dir.filePath(name));
        if (f.open(QIODevice::ReadOnly))
            corpus.push_back(f.readAll());
    }
    if (corpus.empty()) {
        std::fprintf(stderr, "%s: no corpus files in %s\n", argv[0], argv[1]);
        return 2;
    }
    for (const QByteArray& c : corpus)
        run(c);
    std::mt19937 rng(1);
    for (long i = 0; i < count; ++i)
        run(mutate(corpus[std::size_t(rng() % corpus.size())], rng));
    std::printf("%zu corpus files and %ld mutations, every contract held\n", corpus.size(), count);
    return 0;
}
