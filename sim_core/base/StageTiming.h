#pragma once
// The time one stage of a pipeline took, and why it did nothing: one record for the SAR
// snapshot's stages and the visual and IR sensors' alike, so a timings table shows both.
#include <string>

namespace sarsnap::core {

struct StageTiming {
    std::string stage; ///< the stage's name as Progress::stage reports it
    double ms = 0.0;
    bool skipped = false; ///< nothing to do in this patch (see note)
    bool cached = false;  ///< reused from the previous run (inputs unchanged)
    std::string note;
};

} // namespace sarsnap::core
