#include "fuzz_target.h"

#include "mocap/bvh_reader.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    QString error;
    const auto clip = kg::mocap::readBvhText(QByteArray(reinterpret_cast<const char*>(data), qsizetype(size)),
                                             kg::fuzz::kFileName, &error);
    kg::fuzz::checkError(bool(clip), error);
    if (clip && !(std::isfinite(clip->frameTime) && clip->frameTime > 0))
        kg::fuzz::broken("a BVH was accepted with a frame time that is not finite and positive", QString::number(clip->frameTime));
    return 0;
}
