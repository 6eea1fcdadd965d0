// One fuzz target per file loader: each fuzz_<format>.cpp defines
// LLVMFuzzerTestOneInput, which hands the bytes to the loader exactly as a file's
// contents (the loader's from-bytes entry point, the one its file reader calls) and
// checks the loader's contract: it returns, and on success what it made is finite;
// on failure the message is one line that starts with the file name.
//
// Built two ways (fuzz/CMakeLists.txt): with clang's libFuzzer and ASan + UBSan (the
// `fuzz` preset: kinegraph-fuzz-<format>, run by ctest for a fixed number of runs
// from the committed corpus, fuzz/corpus/<format>/), and in every other build with
// replay_main.cpp, a driver that runs the corpus and a fixed-seed set of mutations of
// it (ctest: fuzz_replay_<format>), so the targets compile and hold everywhere.
#pragma once

#include <QString>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace kg::fuzz {

inline const QString kFileName = QStringLiteral("fuzzed.input");

// A broken contract is a crash on purpose: libFuzzer records the input.
[[noreturn]] inline void broken(const char* what, const QString& detail)
{
    std::fprintf(stderr, "fuzz contract broken: %s: %s\n", what, qPrintable(detail.left(300)));
    std::abort();
}

inline void checkError(bool ok, const QString& error)
{
    if (ok)
        return;
    if (!error.startsWith(kFileName))
        broken("the error does not name the file", error);
    if (error.contains(QLatin1Char('\n')))
        broken("the error is not one line", error);
    if (error.size() > 600)
        broken("the error is longer than 600 characters", error);
}

} // namespace kg::fuzz
