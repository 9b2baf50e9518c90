#pragma once
// Area-true feature footprints on a pixel grid: a pixel belongs to a feature when its
// centre lies inside the feature's footprint, the rule of gdal_rasterize without ALL_TOUCHED, so a
// footprint covers as many pixels as its area holds (OpenCV's fillPoly also takes every pixel its
// outline touches: about half a pixel fat all round). Coordinates are fractional pixel positions
// with pixel centres at +0.5 (PatchGeometry's convention): x along columns, y down the rows.
#include <opencv2/core.hpp>

#include <vector>

namespace sarsnap::core {

/// Writes `value` into the CV_32S `ids` at every pixel whose centre is inside the polygon given by
/// `rings` (outer ring and holes, even-odd over all of them, as GDAL's scanline fill). Rings need
/// not be closed. A centre exactly on a left edge is outside, on a right edge inside (GDAL's
/// floor(x + 0.5) rule; ties have no area).
void fillPolygonCentres(cv::Mat& ids, const std::vector<std::vector<cv::Point2d>>& rings, int value);

/// A line of full width `widthPx` pixels: every pixel whose centre lies within widthPx / 2 of the
/// polyline (round caps and joins). Narrower than one pixel, the footprint cannot be area-true
/// without gaps: the 8-connected one-pixel line through the pixels the polyline crosses.
void drawLineCentres(cv::Mat& ids, const std::vector<cv::Point2d>& pts, double widthPx, int value);

/// A point feature of footprint diameter `diameterPx` pixels: every pixel whose centre lies within
/// the disc, and at least the pixel that holds the point (a footprint smaller than a pixel still
/// shows, as one pixel).
void drawPointCentres(cv::Mat& ids, cv::Point2d p, double diameterPx, int value);

} // namespace sarsnap::core
