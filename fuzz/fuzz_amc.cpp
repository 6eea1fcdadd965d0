// AMC motion against the skeleton of the ASF corpus (fuzz/corpus/asf/two-bones.asf,
// read once): the target fuzzes the motion, fuzz_asf the skeleton.
#include "fuzz_target.h"

#include "mocap/amc_reader.h"
#include "mocap/asf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const auto skeleton = [] {
        QString error;
        auto s = kg::mocap::readAsfFile(QStringLiteral(KG_FUZZ_CORPUS "/asf/two-bones.asf"), &error);
        if (!s)
            kg::fuzz::broken("the AMC target's own skeleton does not load", error);
        return *s;
    }();
    QString error;
    const auto clip = kg::mocap::readAmcText(QByteArray(reinterpret_cast<const char*>(data), qsizetype(size)),
                                             kg::fuzz::kFileName, skeleton, &error);
    kg::fuzz::checkError(bool(clip), error);
    return 0;
}
