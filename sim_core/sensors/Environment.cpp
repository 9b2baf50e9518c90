#include "sensors/Environment.h"

#include "base/Error.h"

#include <sstream>

namespace sarsnap::core {

const char* bandName(IrBand b) { return b == IrBand::Mwir ? "mwir" : "lwir"; }

IrBand parseBand(const std::string& s, const std::string& field)
{
    if (s == "lwir") return IrBand::Lwir;
    if (s == "mwir") return IrBand::Mwir;
    throw InputError(describe("request", field, "'" + s + "' is not a band: must be 'lwir' (8-12 um) or 'mwir' (3-5 um)"));
}

void bandLimitsUm(IrBand b, double& fromUm, double& toUm)
{
    if (b == IrBand::Mwir) {
        fromUm = 3.0;
        toUm = 5.0;
    } else {
        fromUm = 8.0;
        toUm = 12.0;
    }
}

Environment environmentPreset(const std::string& preset, const Environment& base, const std::string& field)
{
    if (preset != "day" && preset != "night")
        throw InputError(describe("request", field, "'" + preset + "' is not a preset: must be 'day' or 'night'"));
    Environment e = base;
    const std::string date = base.time.size() >= 10 ? base.time.substr(0, 10) : "2026-06-21";
    e.time = date + (preset == "day" ? "T14:00" : "T02:00");
    e.cloud = 0;
    return e;
}

SensorSet parseSensors(const std::string& list, const std::string& field)
{
    SensorSet s{false, false, false};
    std::stringstream in(list);
    std::string item;
    bool any = false;
    while (std::getline(in, item, ',')) {
        if (item == "sar") s.sar = true;
        else if (item == "visual") s.visual = true;
        else if (item == "ir") s.ir = true;
        else throw InputError(describe("request", field, "'" + item + "' is not a sensor: must be sar, visual or ir (comma separated)"));
        any = true;
    }
    if (!any) throw InputError(describe("request", field, "is empty: give at least one of sar, visual, ir"));
    return s;
}

std::string sensorsText(const SensorSet& s)
{
    std::string t;
    for (auto [on, name] : {std::pair{s.sar, "sar"}, std::pair{s.visual, "visual"}, std::pair{s.ir, "ir"}})
        if (on) t += (t.empty() ? "" : ",") + std::string(name);
    return t;
}

} // namespace sarsnap::core
