// The shared CMU mocap folder for tests (../shared/data/mocap beside the source tree,
// or $KINEGRAPH_MOCAP_DIR). REQUIRE_MOCAP_DATA(dir) declares `dir` and skips the
// test with a clear message when the data is absent. Needs KG_SOURCE_DIR.
#pragma once

#include "mocap/data_dir.h"

#include <QTest>

#define REQUIRE_MOCAP_DATA(dir)                                                                          \
    const QString dir = ::kg::mocap::sharedMocapDir(QStringLiteral(KG_SOURCE_DIR));                     \
    if (dir.isEmpty())                                                                                   \
        QSKIP("CMU mocap files not found: expected " KG_SOURCE_DIR "/../shared/data/mocap/SOURCES.md "  \
              "(or $KINEGRAPH_MOCAP_DIR)")
