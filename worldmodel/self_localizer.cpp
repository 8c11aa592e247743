// SPDX-License-Identifier: MIT
#include "worldmodel/self_localizer.h"

#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include "sim/pitch/dimensions.h"

namespace rc2d::wm {

namespace {

using geom::kPi;
using geom::normalizeRad;
using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

constexpr double kDeg = kPi / 180.0;
// A quantity rounded to a step s is off by U(-s/2, s/2): variance s²/12.
constexpr double kDirVar = kDeg * kDeg / 12.0;   // directions rounded to whole degrees
constexpr double kRoundVar = 0.1 * 0.1 / 12.0;   // distances rounded to 0.1 m
// Mahalanobis² beyond which the predicted pose contradicts the flags (3 degrees of freedom:
// p < 1e-6): the prediction is dropped, not averaged in.
constexpr double kPriorGate = 30.0;

struct FlagObs {
    Vec2 world;    // own-frame landmark position
    Vec2 rel;      // observed position in the head frame
    double var_r;  // radial variance (m²)
    double var_t;  // tangential variance (m²)
};

struct LineObs {
    Line own;
    double dist;   // along the head ray
    double dir_rad;
};

/// theta (angle from the head direction to the line's normal) from the reported DIR
/// (rcssserver-model.md §9.2: DIR = theta - 90° if theta > 0 else theta + 90°).
double thetaFromLineDir(double dir_deg) {
    return (dir_deg > 0.0 ? dir_deg - 90.0 : dir_deg + 90.0) * kDeg;
}

/// Normal (from the player towards the line) for a line: the outward normal when inside the
/// pitch, reversed when the player is beyond that line.
double normalFor(Line own, Vec2 p) {
    const double n = Landmarks::outwardNormalRad(own);
    return Landmarks::beyond(own, p) > 0.0 ? normalizeRad(n + kPi) : n;
}

Vec2 pointOn(Line own) {
    switch (own) {
        case Line::Right: return {pitch::kHalfLength, 0.0};
        case Line::Left: return {-pitch::kHalfLength, 0.0};
        case Line::Top: return {0.0, -pitch::kHalfWidth};
        case Line::Bottom: return {0.0, pitch::kHalfWidth};
    }
    return {};
}

/// Closed-form 2-D rigid fit (weighted Procrustes) of head-frame observations onto the flags:
/// a starting point for Gauss-Newton that needs no prior.
bool procrustes(const std::vector<FlagObs>& flags, Vec2& pos, double& head) {
    if (flags.size() < 2) return false;
    double wsum = 0.0;
    Vec2 fc, rc;
    for (const auto& f : flags) {
        const double w = 1.0 / (f.var_r + f.var_t);
        wsum += w;
        fc += f.world * w;
        rc += f.rel * w;
    }
    fc = fc / wsum;
    rc = rc / wsum;
    double sc = 0.0, ss = 0.0;
    for (const auto& f : flags) {
        const double w = 1.0 / (f.var_r + f.var_t);
        const Vec2 a = f.rel - rc, b = f.world - fc;
        sc += w * a.dot(b);
        ss += w * a.cross(b);
    }
    if (std::abs(sc) + std::abs(ss) < 1e-9) return false;
    head = std::atan2(ss, sc);
    pos = fc - rc.rotated(head);
    return true;
}

}  // namespace

std::optional<PoseEstimate> SelfLocalizer::localize(const net::See& see,
                                                    const std::optional<PoseEstimate>& prior) const {
    std::vector<FlagObs> flags;
    flags.reserve(see.landmarks.size());
    for (const auto& lm : see.landmarks) {
        if (lm.close || !lm.obs.dist) continue;
        const auto world = landmarks_.position(lm.name);
        if (!world) continue;
        const double d = *lm.obs.dist;
        const double a = lm.obs.dir_deg * kDeg;
        // exp(Q(ln d, q)) is off by a factor exp(U(-q/2, q/2)): relative variance q²/12.
        const double var_r = d * d * qstep_l_ * qstep_l_ / 12.0 + kRoundVar;
        const double var_t = d * d * kDirVar + 1e-6;
        flags.push_back({*world, Vec2::polar(d, a), var_r, var_t});
    }
    std::optional<LineObs> line;
    for (const auto& l : see.lines) {
        if (!l.obs.dist) continue;
        const Line own = landmarks_.ownFrame(static_cast<Line>(l.which));
        line = LineObs{own, *l.obs.dist, l.obs.dir_deg * kDeg};
        break;  // inside the pitch only one line is seen; outside, the first is enough
    }

    // Starting point: the flags alone, else the prior, else one flag plus the line.
    Vec2 pos;
    double head = 0.0;
    bool have_start = procrustes(flags, pos, head);
    if (!have_start && prior) {
        pos = prior->pos;
        head = prior->head_rad;
        have_start = !flags.empty() || line.has_value();
    }
    if (!have_start && flags.size() == 1 && line) {
        const double theta = thetaFromLineDir(line->dir_rad / kDeg);
        head = normalizeRad(Landmarks::outwardNormalRad(line->own) - theta);
        pos = flags[0].world - flags[0].rel.rotated(head);
        // Beyond the line the normal is reversed: redo with the corrected normal.
        head = normalizeRad(normalFor(line->own, pos) - theta);
        pos = flags[0].world - flags[0].rel.rotated(head);
        have_start = true;
    }
    if (!have_start) return std::nullopt;

    Mat3 info;
    bool line_used = false;
    // Gauss-Newton from the start point; with_prior adds the predicted pose as a measurement.
    auto fit = [&](bool with_prior, Vec2& pos, double& head) -> bool {
        line_used = false;
        for (int iter = 0; iter < 5; ++iter) {
            info.setZero();
            Vec3 grad = Vec3::Zero();
            const double c = std::cos(head), s = std::sin(head);
            for (const auto& f : flags) {
                const Vec2 w = f.world - pos;
                const Vec2 q{c * w.x + s * w.y, -s * w.x + c * w.y};  // R(-head)·w
                const Vec2 e = q - f.rel;
                const double rn = f.rel.norm();
                const Vec2 u = rn > 1e-6 ? f.rel / rn : Vec2{1.0, 0.0};
                const Vec2 ut{-u.y, u.x};
                // d q / d(x, y, head)
                const Vec2 dqx{-c, s}, dqy{-s, -c}, dqh{q.y, -q.x};
                const Vec3 jr(u.dot(dqx), u.dot(dqy), u.dot(dqh));
                const Vec3 jt(ut.dot(dqx), ut.dot(dqy), ut.dot(dqh));
                info += jr * jr.transpose() / f.var_r + jt * jt.transpose() / f.var_t;
                grad += jr * (u.dot(e) / f.var_r) + jt * (ut.dot(e) / f.var_t);
            }
            if (line) {
                const double theta = thetaFromLineDir(line->dir_rad / kDeg);
                const double n = normalFor(line->own, pos);
                // Head: theta = n - head.
                const double eh = normalizeRad(head - (n - theta));
                const Vec3 jh(0.0, 0.0, 1.0);
                info += jh * jh.transpose() / kDirVar;
                grad += jh * (eh / kDirVar);
                // Distance to the line along its normal = D cos(theta).
                const Vec2 nv = Vec2::polar(1.0, n);
                const double ed = (pointOn(line->own) - pos).dot(nv) - line->dist * std::cos(theta);
                const double var_d = line->dist * line->dist * qstep_l_ * qstep_l_ / 12.0 +
                                     kRoundVar + std::pow(line->dist * std::sin(theta), 2) * kDirVar;
                const Vec3 jd(-nv.x, -nv.y, 0.0);
                info += jd * jd.transpose() / var_d;
                grad += jd * (ed / var_d);
                line_used = true;
            }
            if (with_prior) {
                Mat3 pc;
                for (int i = 0; i < 9; ++i) pc(i / 3, i % 3) = prior->cov[i];
                const Mat3 pinfo = pc.inverse();
                const Vec3 ep(pos.x - prior->pos.x, pos.y - prior->pos.y,
                              normalizeRad(head - prior->head_rad));
                info += pinfo;
                grad += pinfo * ep;
            }
            const Eigen::LDLT<Mat3> ldlt(info);
            if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1e-12) return false;
            const Vec3 step = -ldlt.solve(grad);
            if (!step.allFinite()) return false;
            pos += Vec2{step(0), step(1)};
            head = normalizeRad(head + step(2));
            if (step.norm() < 1e-7) break;
        }
        return true;
    };
    bool use_prior = prior.has_value();
    if (use_prior && flags.size() >= 2) {
        // The prior may be wrong (a move the server refused, a trainer or referee placing us,
        // a collision): fuse it only if the flags alone agree with it.
        Vec2 p_alone = pos;
        double h_alone = head;
        if (fit(false, p_alone, h_alone)) {
            Mat3 pc;
            for (int i = 0; i < 9; ++i) pc(i / 3, i % 3) = prior->cov[i];
            const Mat3 s_cov = info.inverse() + pc;
            const Vec3 d(p_alone.x - prior->pos.x, p_alone.y - prior->pos.y,
                         normalizeRad(h_alone - prior->head_rad));
            const double m2 = d.dot(s_cov.inverse() * d);
            if (!std::isfinite(m2) || m2 > kPriorGate) {
                use_prior = false;
                pos = p_alone;
                head = h_alone;
            }
        }
    }
    if (!fit(use_prior, pos, head)) return std::nullopt;
    const Mat3 cov = info.inverse();
    if (!cov.allFinite() || cov(0, 0) <= 0.0 || cov(1, 1) <= 0.0 || cov(2, 2) <= 0.0)
        return std::nullopt;
    PoseEstimate out;
    out.pos = pos;
    out.head_rad = head;
    for (int i = 0; i < 9; ++i) out.cov[i] = cov(i / 3, i % 3);
    out.flags_used = static_cast<int>(flags.size());
    out.line_used = line_used;
    return out;
}

}  // namespace rc2d::wm
