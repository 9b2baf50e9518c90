#include "patch/FeatureRaster.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace sarsnap::core {

namespace {

/// Fills the pixels of row r whose centres lie in (xa, xb] (GDAL: floor(xa + 0.5) .. floor(xb + 0.5) - 1).
inline void fillSpan(cv::Mat& ids, int r, double xa, double xb, int value)
{
    const int a = std::max(0, static_cast<int>(std::floor(xa + 0.5)));
    const int b = std::min(ids.cols, static_cast<int>(std::floor(xb + 0.5)));
    int* row = ids.ptr<int>(r);
    for (int c = a; c < b; ++c) row[c] = value;
}

/// Rows whose centre y = r + 0.5 lies in [y0, y1), clipped to the grid.
inline void rowRange(double y0, double y1, int rows, int& ra, int& rb)
{
    ra = std::max(0, static_cast<int>(std::ceil(y0 - 0.5)));
    rb = std::min(rows, static_cast<int>(std::ceil(y1 - 0.5)));
}

/// The x-interval where the row's centre line y crosses a convex polygon (empty: lo > hi).
void convexSpan(const cv::Point2d* p, int count, double y, double& lo, double& hi)
{
    lo = 1e300;
    hi = -1e300;
    for (int i = 0; i < count; ++i) {
        const cv::Point2d& a = p[i];
        const cv::Point2d& b = p[(i + 1) % count];
        if ((a.y <= y) == (b.y <= y)) continue;
        const double x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    }
}

/// Pixels whose centre lies within hw of the segment a-b (a capsule: convex, so each row's part is
/// one interval, the union of the rectangle's and the two end discs' intervals).
void fillCapsule(cv::Mat& ids, cv::Point2d a, cv::Point2d b, double hw, int value)
{
    int ra = 0, rb = 0;
    rowRange(std::min(a.y, b.y) - hw, std::max(a.y, b.y) + hw + 1e-12, ids.rows, ra, rb);
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    cv::Point2d quad[4];
    const bool hasQuad = len > 1e-12;
    if (hasQuad) {
        const cv::Point2d nrm(-(b.y - a.y) / len * hw, (b.x - a.x) / len * hw);
        quad[0] = a + nrm;
        quad[1] = b + nrm;
        quad[2] = b - nrm;
        quad[3] = a - nrm;
    }
    const double hw2 = hw * hw;
    for (int r = ra; r < rb; ++r) {
        const double y = r + 0.5;
        double lo = 1e300, hi = -1e300;
        for (const cv::Point2d& e : {a, b}) {
            const double dy = y - e.y;
            if (dy * dy > hw2) continue;
            const double dx = std::sqrt(hw2 - dy * dy);
            lo = std::min(lo, e.x - dx);
            hi = std::max(hi, e.x + dx);
        }
        if (hasQuad) {
            double ql = 0, qh = 0;
            convexSpan(quad, 4, y, ql, qh);
            lo = std::min(lo, ql);
            hi = std::max(hi, qh);
        }
        // Centres within the closed interval [lo, hi] (the left end nudged), so a line exactly one
        // pixel wide on pixel centres keeps its pixels.
        if (lo <= hi) fillSpan(ids, r, lo - 1e-9, hi, value);
    }
}

} // namespace

void fillPolygonCentres(cv::Mat& ids, const std::vector<std::vector<cv::Point2d>>& rings, int value)
{
    double ymin = 1e300, ymax = -1e300;
    for (const auto& ring : rings)
        for (const auto& p : ring) {
            ymin = std::min(ymin, p.y);
            ymax = std::max(ymax, p.y);
        }
    int ra = 0, rb = 0;
    rowRange(ymin, ymax, ids.rows, ra, rb);
    if (ra >= rb) return;
    // Crossings per row, collected edge by edge (cost: the crossings, not rows x edges).
    std::vector<std::vector<double>> xs(static_cast<std::size_t>(rb - ra));
    for (const auto& ring : rings) {
        const std::size_t m = ring.size();
        if (m < 3) continue;
        for (std::size_t i = 0; i < m; ++i) {
            const cv::Point2d& p = ring[i];
            const cv::Point2d& q = ring[(i + 1) % m];
            if (p.y == q.y) continue;
            const cv::Point2d& lo = p.y < q.y ? p : q;
            const cv::Point2d& hi = p.y < q.y ? q : p;
            int ea = 0, eb = 0;
            rowRange(lo.y, hi.y, ids.rows, ea, eb); // y in [lo.y, hi.y): GDAL's dy >= dy1 && dy < dy2
            const double slope = (hi.x - lo.x) / (hi.y - lo.y);
            for (int r = std::max(ea, ra); r < std::min(eb, rb); ++r) xs[r - ra].push_back(lo.x + (r + 0.5 - lo.y) * slope);
        }
    }
    for (int r = ra; r < rb; ++r) {
        auto& v = xs[r - ra];
        std::sort(v.begin(), v.end());
        for (std::size_t i = 0; i + 1 < v.size(); i += 2) fillSpan(ids, r, v[i], v[i + 1], value);
    }
}

void drawLineCentres(cv::Mat& ids, const std::vector<cv::Point2d>& pts, double widthPx, int value)
{
    if (pts.empty()) return;
    if (widthPx < 1.0) {
        // OpenCV's pixel centres sit at integers.
        constexpr int kShift = 8;
        std::vector<cv::Point> q;
        for (const auto& p : pts)
            q.emplace_back(static_cast<int>(std::lround((p.x - 0.5) * (1 << kShift))),
                           static_cast<int>(std::lround((p.y - 0.5) * (1 << kShift))));
        if (q.size() == 1) q.push_back(q.front());
        cv::polylines(ids, std::vector<std::vector<cv::Point>>{q}, false, cv::Scalar(value), 1, cv::LINE_8, kShift);
        return;
    }
    const double hw = widthPx / 2;
    if (pts.size() == 1) fillCapsule(ids, pts[0], pts[0], hw, value);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) fillCapsule(ids, pts[i], pts[i + 1], hw, value);
}

void drawPointCentres(cv::Mat& ids, cv::Point2d p, double diameterPx, int value)
{
    fillCapsule(ids, p, p, diameterPx / 2, value);
    const int c = static_cast<int>(std::floor(p.x)), r = static_cast<int>(std::floor(p.y));
    if (c >= 0 && r >= 0 && c < ids.cols && r < ids.rows) ids.at<int>(r, c) = value;
}

} // namespace sarsnap::core
