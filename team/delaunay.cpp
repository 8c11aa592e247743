// SPDX-License-Identifier: MIT
#include "team/delaunay.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace rc2d::team {
namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) { return (b - a).cross(c - a); }

// True when d lies strictly inside the circumcircle of the counter-clockwise triangle abc.
bool inCircumcircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const Vec2 ad = a - d, bd = b - d, cd = c - d;
    const double det = ad.squaredNorm() * bd.cross(cd) - bd.squaredNorm() * ad.cross(cd) +
                       cd.squaredNorm() * ad.cross(bd);
    return det > 1e-9;
}

std::array<int, 3> ccw(const std::vector<Vec2>& p, int a, int b, int c) {
    if (orient(p[static_cast<size_t>(a)], p[static_cast<size_t>(b)], p[static_cast<size_t>(c)]) < 0.0) {
        std::swap(b, c);
    }
    return {a, b, c};
}

}  // namespace

Delaunay::Delaunay(std::vector<Vec2> points) : points_(std::move(points)) {
    const int n = static_cast<int>(points_.size());
    if (n < 3) return;
    for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
            if ((points_[static_cast<size_t>(i)] - points_[static_cast<size_t>(j)]).norm() < 1e-6) return;
        }
    }
    // Bowyer-Watson with a super triangle far outside the points (its vertices n, n+1, n+2).
    double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
    for (const Vec2& p : points_) {
        lo_x = std::min(lo_x, p.x);
        lo_y = std::min(lo_y, p.y);
        hi_x = std::max(hi_x, p.x);
        hi_y = std::max(hi_y, p.y);
    }
    const double span = std::max({hi_x - lo_x, hi_y - lo_y, 1.0}) * 20.0;
    const Vec2 mid{(lo_x + hi_x) / 2, (lo_y + hi_y) / 2};
    std::vector<Vec2> all = points_;
    all.push_back(mid + Vec2{-span, -span});
    all.push_back(mid + Vec2{span, -span});
    all.push_back(mid + Vec2{0.0, span});
    std::vector<std::array<int, 3>> tris{ccw(all, n, n + 1, n + 2)};
    for (int i = 0; i < n; ++i) {
        const Vec2 p = all[static_cast<size_t>(i)];
        std::vector<std::array<int, 3>> keep, bad;
        for (const auto& t : tris) {
            if (inCircumcircle(all[static_cast<size_t>(t[0])], all[static_cast<size_t>(t[1])],
                               all[static_cast<size_t>(t[2])], p)) {
                bad.push_back(t);
            } else {
                keep.push_back(t);
            }
        }
        // The boundary of the cavity: edges of bad triangles not shared by two of them.
        std::map<std::pair<int, int>, int> edges;
        for (const auto& t : bad) {
            for (int k = 0; k < 3; ++k) {
                const int a = t[static_cast<size_t>(k)], b = t[static_cast<size_t>((k + 1) % 3)];
                ++edges[{std::min(a, b), std::max(a, b)}];
            }
        }
        for (const auto& t : bad) {
            for (int k = 0; k < 3; ++k) {
                const int a = t[static_cast<size_t>(k)], b = t[static_cast<size_t>((k + 1) % 3)];
                if (edges[{std::min(a, b), std::max(a, b)}] == 1) keep.push_back(ccw(all, a, b, i));
            }
        }
        tris = std::move(keep);
    }
    for (const auto& t : tris) {
        if (t[0] < n && t[1] < n && t[2] < n) triangles_.push_back(t);
    }
    // Hull edges: used by exactly one real triangle.
    std::map<std::pair<int, int>, int> use;
    for (const auto& t : triangles_) {
        for (int k = 0; k < 3; ++k) {
            const int a = t[static_cast<size_t>(k)], b = t[static_cast<size_t>((k + 1) % 3)];
            ++use[{std::min(a, b), std::max(a, b)}];
        }
    }
    for (const auto& [e, count] : use) {
        if (count == 1) hull_.push_back({e.first, e.second});
    }
}

Delaunay::Weights Delaunay::weights(Vec2 p) const {
    Weights w;
    if (!valid()) return w;
    for (const auto& t : triangles_) {
        const Vec2 a = points_[static_cast<size_t>(t[0])], b = points_[static_cast<size_t>(t[1])],
                   c = points_[static_cast<size_t>(t[2])];
        const double area = orient(a, b, c);
        const double wa = orient(p, b, c) / area, wb = orient(a, p, c) / area;
        const double wc = 1.0 - wa - wb;
        if (wa >= -1e-9 && wb >= -1e-9 && wc >= -1e-9) {
            w.index = t;
            w.weight = {std::max(0.0, wa), std::max(0.0, wb), std::max(0.0, wc)};
            const double s = w.weight[0] + w.weight[1] + w.weight[2];
            for (double& x : w.weight) x /= s;
            return w;
        }
    }
    // Outside the hull: the nearest point on a hull edge.
    double best = 1e18;
    for (const auto& e : hull_) {
        const Vec2 a = points_[static_cast<size_t>(e[0])], b = points_[static_cast<size_t>(e[1])];
        const Vec2 ab = b - a;
        const double u = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
        const double d = (a + ab * u - p).squaredNorm();
        if (d < best) {
            best = d;
            w.index = {e[0], e[1], e[1]};
            w.weight = {1.0 - u, u, 0.0};
        }
    }
    return w;
}

}  // namespace rc2d::team
