#include "fuzz_target.h"

#include "take/take.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    kg::take::Take take;
    QString error;
    const bool ok = kg::take::parseTake(QByteArray(reinterpret_cast<const char*>(data), qsizetype(size)), kg::fuzz::kFileName,
                                        &take, &error);
    kg::fuzz::checkError(ok, error);
    if (ok) {
        if (!std::isfinite(take.rate) || take.rate <= 0)
            kg::fuzz::broken("a take was accepted with a rate that is not finite and positive", QString::number(take.rate));
        for (double t : take.times)
            if (!std::isfinite(t))
                kg::fuzz::broken("a take was accepted with a time that is not finite", QString::number(t));
        for (const auto& tracker : take.samples)
            for (const kg::TrackerSample& s : tracker)
                if (s.valid && (!s.pose.position.allFinite() || !s.pose.rotation.coeffs().allFinite()))
                    kg::fuzz::broken("a take was accepted with a sample that is not finite", {});
    }
    return 0;
}
