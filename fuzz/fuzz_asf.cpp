#include "fuzz_target.h"

#include "mocap/asf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    QString error;
    const auto skeleton = kg::mocap::readAsfText(QByteArray(reinterpret_cast<const char*>(data), qsizetype(size)),
                                                 kg::fuzz::kFileName, &error);
    kg::fuzz::checkError(bool(skeleton), error);
    return 0;
}
