#include "scene/FeatureSource.h"

#include "base/Error.h"
#include "scene/GdalOpen.h"

#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <map>
#include <memory>

namespace sarsnap::core {

namespace {

bool endsWith(const std::string& s, const std::string& suffix)
{
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Parses the OSM driver's other_tags hstore: "key"=>"value","key2"=>"value2".
std::map<std::string, std::string> parseHstore(const char* s)
{
    std::map<std::string, std::string> out;
    if (!s) return out;
    std::string text(s);
    std::size_t i = 0;
    auto readQuoted = [&](std::string& dst) {
        dst.clear();
        while (i < text.size() && text[i] != '"') ++i;
        if (i >= text.size()) return false;
        ++i;
        while (i < text.size() && text[i] != '"') {
            if (text[i] == '\\' && i + 1 < text.size()) ++i;
            dst += text[i++];
        }
        ++i;
        return true;
    };
    std::string k, v;
    while (readQuoted(k)) {
        const auto arrow = text.find("=>", i);
        if (arrow == std::string::npos) break;
        i = arrow + 2;
        if (!readQuoted(v)) break;
        out[k] = v;
    }
    return out;
}

void appendRing(const OGRLineString* ls, std::vector<LatLon>& ring, bool dropClosing)
{
    const int n = ls->getNumPoints();
    for (int i = 0; i < n; ++i) ring.push_back({ls->getY(i), ls->getX(i)});
    if (dropClosing && ring.size() > 1 && ring.front().latDeg == ring.back().latDeg && ring.front().lonDeg == ring.back().lonDeg)
        ring.pop_back();
}

/// Splits a geometry (already in WGS84 lon/lat order) into simple parts.
void collectParts(const OGRGeometry* g, std::vector<std::pair<GeometryKind, std::vector<std::vector<LatLon>>>>& parts)
{
    if (!g) return;
    switch (wkbFlatten(g->getGeometryType())) {
    case wkbPoint: {
        const auto* p = g->toPoint();
        parts.push_back({GeometryKind::Point, {{{p->getY(), p->getX()}}}});
        break;
    }
    case wkbLineString: {
        std::vector<LatLon> ring;
        appendRing(g->toLineString(), ring, false);
        if (ring.size() >= 2) parts.push_back({GeometryKind::Line, {ring}});
        break;
    }
    case wkbPolygon: {
        const auto* poly = g->toPolygon();
        std::vector<std::vector<LatLon>> rings;
        if (!poly->getExteriorRing()) break;
        rings.emplace_back();
        appendRing(poly->getExteriorRing(), rings.back(), true);
        if (rings.back().size() < 3) break;
        for (int i = 0; i < poly->getNumInteriorRings(); ++i) {
            rings.emplace_back();
            appendRing(poly->getInteriorRing(i), rings.back(), true);
            if (rings.back().size() < 3) rings.pop_back();
        }
        parts.push_back({GeometryKind::Polygon, std::move(rings)});
        break;
    }
    case wkbMultiPoint:
    case wkbMultiLineString:
    case wkbMultiPolygon:
    case wkbGeometryCollection: {
        const auto* c = g->toGeometryCollection();
        for (int i = 0; i < c->getNumGeometries(); ++i) collectParts(c->getGeometryRef(i), parts);
        break;
    }
    default:
        if (g->hasCurveGeometry()) {
            std::unique_ptr<OGRGeometry> lin(g->getLinearGeometry());
            collectParts(lin.get(), parts);
        }
        break;
    }
}

} // namespace

std::string gdalPathFor(const std::string& path)
{
    if (path.rfind("/vsi", 0) == 0) return path;
    if (endsWith(path, ".gz")) return "/vsigzip/" + path;
    if (endsWith(path, ".zip")) {
        // GDAL needs the member's name: take the archive's only data file (SRTM tiles ship that
        // way; GDAL's own .aux.xml side files do not count).
        const std::string vsi = "/vsizip/" + path;
        char** list = VSIReadDir(vsi.c_str());
        std::string member;
        int files = 0;
        for (char** it = list; it && *it; ++it) {
            const std::string name = *it;
            if (endsWith(name, ".aux.xml") || endsWith(name, ".ovr")) continue;
            member = name;
            ++files;
        }
        CSLDestroy(list);
        return files == 1 ? vsi + "/" + member : vsi;
    }
    return path;
}

std::vector<Feature> loadFeatures(const std::string& path, const FeatureMapping& mapping, const std::vector<std::string>& layers,
                                  bool sarOnly, FeatureLoadReport* report)
{
    GDALAllRegister();
    FeatureLoadReport rep;
    rep.path = path;
    CPLErrorReset();
    GDALDatasetUniquePtr ds(GDALDataset::Open(gdalPathFor(path).c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    if (!ds) throwOpenError(path, gdalPathFor(path), "a vector feature source");
    for (const auto& name : layers)
        if (!ds->GetLayerByName(name.c_str())) throw InputError(describe(path, "layers", "no layer named '" + name + "'"));

    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::map<OGRLayer*, std::unique_ptr<OGRCoordinateTransformation>> transforms;

    std::vector<Feature> out;
    // Dataset-level iteration works for every driver, including OSM, whose layers must be read
    // interleaved.
    ds->ResetReading();
    OGRLayer* layer = nullptr;
    for (OGRFeatureUniquePtr f(ds->GetNextFeature(&layer, nullptr, nullptr, nullptr)); f;
         f.reset(ds->GetNextFeature(&layer, nullptr, nullptr, nullptr))) {
        if (!layer) continue;
        const std::string layerName = layer->GetName();
        if (!layers.empty() && std::find(layers.begin(), layers.end(), layerName) == layers.end()) continue;
        ++rep.read;
        const OGRFeatureDefn* defn = f->GetDefnRef();
        const int otherTagsIdx = defn->GetFieldIndex("other_tags");
        std::map<std::string, std::string> other;
        if (otherTagsIdx >= 0 && f->IsFieldSetAndNotNull(otherTagsIdx)) other = parseHstore(f->GetFieldAsString(otherTagsIdx));
        auto attr = [&](const std::string& key) -> std::string {
            if (key == "@layer") return layerName;
            const int idx = defn->GetFieldIndex(key.c_str());
            if (idx >= 0) return f->IsFieldSetAndNotNull(idx) ? f->GetFieldAsString(idx) : "";
            auto it = other.find(key);
            return it == other.end() ? "" : it->second;
        };
        const auto mapped = mapping.map(attr);
        if (!mapped) {
            ++rep.unmapped;
            continue;
        }
        OGRGeometry* g = f->GetGeometryRef();
        if (!g || g->IsEmpty()) {
            ++rep.unmapped;
            continue;
        }
        const OGRSpatialReference* srs = g->getSpatialReference();
        if (!srs) srs = layer->GetSpatialRef();
        std::unique_ptr<OGRGeometry> geom(g->clone());
        if (srs && !(srs->IsGeographic() && srs->IsSameGeogCS(&wgs84) &&
                     srs->GetDataAxisToSRSAxisMapping() == wgs84.GetDataAxisToSRSAxisMapping())) {
            auto& ct = transforms[layer];
            if (!ct) {
                OGRSpatialReference src(*srs);
                src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
                ct.reset(OGRCreateCoordinateTransformation(&src, &wgs84));
                if (!ct) throw InputError(describe(path, layerName, "no transformation from the layer's CRS to WGS84"));
            }
            if (geom->transform(ct.get()) != OGRERR_NONE) {
                ++rep.unmapped;
                continue;
            }
        }
        std::vector<std::pair<GeometryKind, std::vector<std::vector<LatLon>>>> parts;
        collectParts(geom.get(), parts);
        for (auto& [kind, rings] : parts) {
            Feature feat;
            feat.code = mapped->code;
            feat.material = mapped->material;
            feat.heightM = mapped->heightM;
            feat.sarOnly = sarOnly || mapped->sarOnly;
            feat.kind = kind;
            feat.priority = mapped->priority;
            feat.widthM = kind == GeometryKind::Line    ? (mapped->widthM > 0 ? mapped->widthM : 5.0)
                          : kind == GeometryKind::Point ? mapped->footprintM
                                                        : 0.0;
            feat.rings = std::move(rings);
            updateBounds(feat);
            out.push_back(std::move(feat));
            ++rep.mapped;
        }
        if (mapped->heightSource == "default" || mapped->heightSource == "class default") ++rep.heightFromDefault;
    }
    if (report) *report = rep;
    return out;
}

std::string guessMappingName(const std::string& path)
{
    GDALAllRegister();
    GDALDatasetUniquePtr ds(GDALDataset::Open(gdalPathFor(path).c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    if (!ds) throwOpenError(path, gdalPathFor(path), "a vector feature source");
    if (std::string(ds->GetDriverName()) == "OSM") return "osm";
    for (int i = 0; i < ds->GetLayerCount(); ++i) {
        OGRLayer* l = ds->GetLayer(i);
        const std::string name = l->GetName();
        if (name == "buildingpart" || name == "waterdeel" || name == "trafficarea" || name == "plantcover" ||
            name == "onbegroeidterreindeel" || name == "pand" || name == "wegdeel")
            return "bgt";
        const OGRFeatureDefn* d = l->GetLayerDefn();
        if (d->GetFieldIndex("FID") >= 0 && d->GetFieldIndex("SMC") >= 0) return "dfad";
    }
    return "osm";
}

} // namespace sarsnap::core
