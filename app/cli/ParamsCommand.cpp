// sarsnap-cli params [--json]: every request field from the one table (sar/RequestFields.h),
// with its default, allowed values, unit, the stage its change re-runs and what it means.
#include "Commands.h"

#include "base/Error.h"
#include "sar/RequestFields.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace sarsnap::cli {

namespace {

const char* kHelp = "usage: sarsnap-cli params [--json]\n"
                    "  Lists every field of a snapshot request (the JSON of snapshot --params and of a session):\n"
                    "  its path, type, default, allowed values and unit, the stage its change re-runs from, and\n"
                    "  what it means. --json prints the same as a JSON array of objects.\n";

} // namespace

int paramsCommand(const std::vector<std::string>& args)
{
    bool json = false;
    for (const std::string& a : args) {
        if (a == "--help" || a == "-h") {
            std::cout << kHelp;
            return 0;
        }
        if (a == "--json") json = true;
        else throw core::InputError("params: unknown option '" + a + "' (see sarsnap-cli params --help)");
    }
    if (json) {
        std::cout << core::fieldsJson().dump(2) << "\n";
        return 0;
    }
    std::size_t width = 0;
    for (const core::RequestField& f : core::requestFields()) width = std::max(width, f.path.size());
    const core::SnapshotRequest defaults;
    for (const core::RequestField& f : core::requestFields()) {
        std::string d = f.toJson(defaults).dump();
        if (d.size() > 40) d = d.substr(0, 37) + "...";
        std::printf("%-*s  %-11s  default %-12s  %-11s  %s\n", static_cast<int>(width), f.path.c_str(), core::fieldTypeName(f.type),
                    d.c_str(), core::stageName(f.stage), f.description.c_str());
        if (f.isNumeric() || f.type == core::FieldType::Choice)
            std::printf("%-*s  allowed: %s\n", static_cast<int>(width), "", core::describeRange(f).c_str());
    }
    return 0;
}

} // namespace sarsnap::cli
