#include "CliArgs.h"

#include "base/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sarsnap::cli {

using core::InputError;

CliArgs::CliArgs(const std::vector<std::string>& args, const std::vector<std::string>& valueOptions, const std::vector<std::string>& flags)
{
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.rfind("--", 0) != 0 || a == "--") {
            positional_.push_back(a);
            continue;
        }
        std::string name = a.substr(2), val;
        bool inlineValue = false;
        if (auto eq = name.find('='); eq != std::string::npos) {
            val = name.substr(eq + 1);
            name = name.substr(0, eq);
            inlineValue = true;
        }
        if (std::find(flags.begin(), flags.end(), name) != flags.end()) {
            if (inlineValue) throw InputError("option --" + name + " takes no value");
            flags_.push_back(name);
        } else if (std::find(valueOptions.begin(), valueOptions.end(), name) != valueOptions.end()) {
            if (!inlineValue) {
                if (i + 1 >= args.size()) throw InputError("option --" + name + " needs a value");
                val = args[++i];
            }
            values_[name].push_back(val);
        } else {
            throw InputError("unknown option --" + name + " (see --help)");
        }
    }
}

bool CliArgs::flag(const std::string& name) const { return std::find(flags_.begin(), flags_.end(), name) != flags_.end(); }

std::optional<std::string> CliArgs::value(const std::string& name) const
{
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    if (it->second.size() > 1) throw InputError("option --" + name + " given more than once");
    return it->second.front();
}

std::vector<std::string> CliArgs::values(const std::string& name) const
{
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double CliArgs::number(const std::string& option, const std::string& text)
{
    const char* s = text.c_str();
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0' || !std::isfinite(v)) throw InputError("option --" + option + ": '" + text + "' is not a number");
    return v;
}

std::vector<double> CliArgs::numbers(const std::string& option, const std::string& text, std::size_t count)
{
    std::vector<double> out;
    std::stringstream ss(text);
    std::string part;
    while (std::getline(ss, part, ',')) out.push_back(number(option, part));
    if (out.size() != count)
        throw InputError("option --" + option + ": expected " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
    return out;
}

} // namespace sarsnap::cli
