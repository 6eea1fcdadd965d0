// The shared NIST StRD folder for tests (../shared/data/nist-strd beside the source
// tree). REQUIRE_NIST_DATA() skips the test with a clear message when the folder
// (its README.md) is absent, as on a checkout without the shared data; where the
// folder exists, every dataset the test names must read, or it fails.
// Needs KG_SOURCE_DIR.
#pragma once

#include <QFileInfo>
#include <QTest>

#define KG_NIST_DIR KG_SOURCE_DIR "/../shared/data/nist-strd"

#define REQUIRE_NIST_DATA()                                                                  \
    if (!QFileInfo::exists(QStringLiteral(KG_NIST_DIR "/README.md")))                        \
        QSKIP("NIST StRD datasets not found: expected " KG_NIST_DIR "/README.md")
