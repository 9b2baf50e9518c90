#pragma once
// The visual colour table (resources/colours.json): an sRGB colour per surface material, editable
// like the reflectivity tables.
#include <array>
#include <map>
#include <string>

namespace sarsnap::core {

class ColourTable {
public:
    /// Throws InputError naming the file and field.
    static ColourTable load(const std::string& path);
    static ColourTable loadDefault(); ///< resources/colours.json
    /// resources/colours.json, read once per process (the map and out-the-window views' colours).
    static const ColourTable& defaults();
    /// sRGB 0..255 of a scene material, or of "default"; InputError naming the file when neither.
    std::array<unsigned char, 3> forMaterial(const std::string& name) const;

private:
    std::map<std::string, std::array<unsigned char, 3>> byName_;
    std::string path_;
};

} // namespace sarsnap::core
