#pragma once
// Reading JSON files with errors that name the file and the field ("scene.json: dems[0].path:
// missing"). nlohmann::json stays an implementation detail of sim_core's .cpp files.
#include "base/Error.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sarsnap::core {

using Json = nlohmann::json;

/// Parses a JSON file; throws InputError naming the file (and line/column) on failure.
Json readJsonFile(const std::string& path);
/// Parses JSON text; errors are InputError naming `file`.
Json parseJsonText(const std::string& text, const std::string& file);

/// A cursor into a parsed document that remembers its file and field path for error messages.
class JsonField {
public:
    JsonField(const Json& value, std::string file, std::string path = "") : v_(&value), file_(std::move(file)), path_(std::move(path)) {}
    bool has(const std::string& key) const { return v_->is_object() && v_->contains(key); }
    JsonField operator[](const std::string& key) const; ///< required member
    JsonField operator[](std::size_t index) const;      ///< array element
    std::size_t size() const;                           ///< array size (error when not an array)
    bool isArray() const { return v_->is_array(); }
    bool isObject() const { return v_->is_object(); }
    bool isString() const { return v_->is_string(); }
    bool isNumber() const { return v_->is_number(); }
    std::string str() const;
    double num() const;
    int integer() const;
    bool boolean() const;
    std::string strOr(const std::string& key, const std::string& dflt) const { return has(key) ? (*this)[key].str() : dflt; }
    double numOr(const std::string& key, double dflt) const { return has(key) ? (*this)[key].num() : dflt; }
    int intOr(const std::string& key, int dflt) const { return has(key) ? (*this)[key].integer() : dflt; }
    bool boolOr(const std::string& key, bool dflt) const { return has(key) ? (*this)[key].boolean() : dflt; }
    const Json& raw() const { return *v_; }
    /// The keys of an object, in the document's order; fails naming the field when it is not one.
    std::vector<std::string> keys() const;
    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }
    [[noreturn]] void fail(const std::string& what) const;

private:
    const Json* v_;
    std::string file_, path_;
};

} // namespace sarsnap::core
