// AMC motion against the skeleton of the corpus' ASF (fuzz/corpus/amc/skeleton.asf
// is compiled in as a resource-free string: the target fuzzes the motion, not the
// skeleton, which fuzz_asf covers).
#include "fuzz_target.h"

#include "mocap/amc_reader.h"
#include "mocap/asf_reader.h"

namespace {

const char* kSkeleton = R"(:version 1.10
:name fuzz
:units
  mass 1.0
  length 0.45
  angle deg
:documentation
  two bones
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name lhipjoint
     direction 0.7 -0.6 0.3
     length 2.4
     axis 0 20 -20   XYZ
  end
  begin
     id 2
     name lfemur
     direction 0.34 -0.93 0
     length 7.1
     axis 0 0 20   XYZ
    dof rx ry rz
    limits (-160.0 20.0)
           (-70.0 70.0)
           (-60.0 70.0)
  end
:hierarchy
  begin
    root lhipjoint
    lhipjoint lfemur
  end
)";

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const auto skeleton = [] {
        QString error;
        auto s = kg::mocap::readAsfText(QByteArray(kSkeleton), QStringLiteral("skeleton.asf"), &error);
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
