#pragma once
// A small option parser for sarsnap-cli: "--name value" pairs, repeatable options and flags.
// Unknown options and missing values are errors that name the option.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sarsnap::cli {

class CliArgs {
public:
    /// `flags` take no value; every other --option takes exactly one. Throws
    /// core::InputError for unknown options or missing values.
    CliArgs(const std::vector<std::string>& args, const std::vector<std::string>& valueOptions, const std::vector<std::string>& flags);
    bool flag(const std::string& name) const;
    std::optional<std::string> value(const std::string& name) const;
    std::vector<std::string> values(const std::string& name) const;
    const std::vector<std::string>& positional() const { return positional_; }

    /// "a,b,c" -> numbers; throws naming the option when the count or a number is wrong.
    static std::vector<double> numbers(const std::string& option, const std::string& text, std::size_t count);
    static double number(const std::string& option, const std::string& text);

private:
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> flags_;
    std::vector<std::string> positional_;
};

} // namespace sarsnap::cli
