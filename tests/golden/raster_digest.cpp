// sarsnap_raster_digest: what a raster says, without how it is encoded. The golden output
// hashes (output_hashes.sh) hash this program's output instead of the file's bytes, so that a
// libpng, zlib, libtiff or GDAL upgrade that encodes the same image differently (another
// deflate stream, another tag order, another TIFF layout) does not read as a changed simulation.
//
//   sarsnap_raster_digest pixels FILE   the decoded pixels: a short header (size, bands, each
//                                       band's data type) then every band's samples, row by row,
//                                       little-endian, and any colour table
//   sarsnap_raster_digest georef FILE   the georeference as text: size, geotransform (17
//                                       significant digits), AREA_OR_POINT, GCPs, the CRS as
//                                       a PROJ string with its authority code, and each
//                                       band's nodata, scale, offset and unit
//
// Both go to stdout for sha256sum; the georef text is readable, so a changed one can be shown.
// GDAL only (no Qt, no sim_core): the digest must not depend on the code it checks.
#include <cpl_conv.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

int usage()
{
    std::fprintf(stderr, "usage: sarsnap_raster_digest pixels|georef FILE\n");
    return 2;
}

/// Samples in little-endian order whatever the host (the record is shared between machines).
void toLittleEndian(std::vector<unsigned char>& buf, int wordBytes)
{
    const unsigned probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    if (first == 1 || wordBytes <= 1) return;
    for (std::size_t i = 0; i + wordBytes <= buf.size(); i += wordBytes)
        for (int a = 0, b = wordBytes - 1; a < b; ++a, --b) std::swap(buf[i + a], buf[i + b]);
}

int pixels(GDALDataset& ds)
{
    const int w = ds.GetRasterXSize(), h = ds.GetRasterYSize(), n = ds.GetRasterCount();
    std::printf("sarsnap raster pixels v1\n%d x %d, %d bands\n", w, h, n);
    for (int b = 1; b <= n; ++b) std::printf("band %d: %s\n", b, GDALGetDataTypeName(ds.GetRasterBand(b)->GetRasterDataType()));
    for (int b = 1; b <= n; ++b) {
        GDALRasterBand* band = ds.GetRasterBand(b);
        const GDALDataType t = band->GetRasterDataType();
        const int bytes = GDALGetDataTypeSizeBytes(t);
        // Complex types are two words of half the size.
        const int word = GDALDataTypeIsComplex(t) ? bytes / 2 : bytes;
        std::vector<unsigned char> row(static_cast<std::size_t>(w) * bytes);
        for (int y = 0; y < h; ++y) {
            if (band->RasterIO(GF_Read, 0, y, w, 1, row.data(), w, 1, t, 0, 0) != CE_None) {
                std::fprintf(stderr, "sarsnap_raster_digest: cannot read band %d row %d\n", b, y);
                return 1;
            }
            toLittleEndian(row, word);
            std::fwrite(row.data(), 1, row.size(), stdout);
        }
        if (const GDALColorTable* ct = band->GetColorTable()) {
            std::printf("\ncolour table of band %d: %d entries\n", b, ct->GetColorEntryCount());
            for (int i = 0; i < ct->GetColorEntryCount(); ++i) {
                const GDALColorEntry* e = ct->GetColorEntry(i);
                std::printf("%d %d %d %d\n", e->c1, e->c2, e->c3, e->c4);
            }
        }
    }
    return std::ferror(stdout) ? 1 : 0;
}

int georef(GDALDataset& ds)
{
    std::printf("sarsnap raster georef v1\n%d x %d, %d bands\n", ds.GetRasterXSize(), ds.GetRasterYSize(), ds.GetRasterCount());
    double gt[6];
    if (ds.GetGeoTransform(gt) == CE_None)
        std::printf("geotransform %.17g %.17g %.17g %.17g %.17g %.17g\n", gt[0], gt[1], gt[2], gt[3], gt[4], gt[5]);
    else std::printf("geotransform none\n");
    // Whether the geotransform names pixel corners or centres.
    const char* areaOrPoint = ds.GetMetadataItem("AREA_OR_POINT");
    std::printf("area_or_point %s\n", areaOrPoint ? areaOrPoint : "-");
    std::printf("gcps %d\n", ds.GetGCPCount());
    for (int i = 0; i < ds.GetGCPCount(); ++i) {
        const GDAL_GCP& g = ds.GetGCPs()[i];
        std::printf("gcp %.17g %.17g -> %.17g %.17g %.17g\n", g.dfGCPPixel, g.dfGCPLine, g.dfGCPX, g.dfGCPY, g.dfGCPZ);
    }
    // The CRS as a PROJ string (stable across GDAL and PROJ versions, unlike WKT, whose
    // formatting, names and usage areas come from the PROJ database), and its authority code.
    const OGRSpatialReference* srs = ds.GetSpatialRef();
    if (!srs) srs = ds.GetGCPSpatialRef();
    if (srs) {
        char* proj = nullptr;
        if (srs->exportToProj4(&proj) == OGRERR_NONE && proj) std::printf("crs %s\n", proj);
        else std::printf("crs (no PROJ string)\n");
        CPLFree(proj);
        const char* auth = srs->GetAuthorityName(nullptr);
        const char* code = srs->GetAuthorityCode(nullptr);
        std::printf("authority %s:%s\n", auth ? auth : "-", code ? code : "-");
    } else {
        std::printf("crs none\n");
    }
    for (int b = 1; b <= ds.GetRasterCount(); ++b) {
        GDALRasterBand* band = ds.GetRasterBand(b);
        int has = 0;
        const double nodata = band->GetNoDataValue(&has);
        int hasScale = 0, hasOffset = 0;
        const double scale = band->GetScale(&hasScale), offset = band->GetOffset(&hasOffset);
        const char* unit = band->GetUnitType();
        std::printf("band %d: nodata %s%.17g, scale %.17g, offset %.17g, unit '%s'\n", b, has ? "" : "(none) ", has ? nodata : 0.0,
                    hasScale ? scale : 1.0, hasOffset ? offset : 0.0, unit ? unit : "");
    }
    return std::ferror(stdout) ? 1 : 0;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3) return usage();
    const std::string mode = argv[1];
    if (mode != "pixels" && mode != "georef") return usage();
    // No .aux.xml side files read or written: the digest is of the file alone.
    CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
    GDALAllRegister();
    std::unique_ptr<GDALDataset> ds(GDALDataset::Open(argv[2], GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!ds) {
        std::fprintf(stderr, "sarsnap_raster_digest: cannot open %s\n", argv[2]);
        return 1;
    }
    return mode == "pixels" ? pixels(*ds) : georef(*ds);
}
