// SPDX-License-Identifier: MIT
// Per-object motion (rcssserver 19 MPObject::_inc, noise(), wind(), and the goal-post
// handling with nearestPost()/intersect() in object.cpp). Written from the formulas.
#include <algorithm>
#include <cmath>

#include "sim/physics/formulas.h"
#include "sim/physics/internal.h"

namespace rc2d::physics::detail {

namespace {

struct Circle {
    Vec2 c;
    double r = 0.0;
};

// nearestPost(): the post circle in the quadrant of pos, radius grown by the object's size.
Circle nearestPost(const Model& model, Vec2 pos, double size) {
    const double px = kPitchHalfLength - kGoalPostRadius;
    const double py = model.server.goal_width * 0.5 + kGoalPostRadius;
    return {{pos.x > 0.0 ? px : -px, pos.y > 0.0 ? py : -py}, kGoalPostRadius + size};
}

// PVector::between: p inside the axis-aligned box spanned by a and b (edges included).
bool between(Vec2 p, Vec2 a, Vec2 b) {
    if (a.x > b.x) std::swap(a, b);
    if (!(a.x <= p.x && p.x <= b.x)) return false;
    return a.y < b.y ? (a.y <= p.y && p.y <= b.y) : (a.y >= p.y && p.y >= b.y);
}

// intersect(): first crossing of the segment begin->end with a circle centred at the origin,
// using the classic line/circle discriminant; tangents and "leaving from the rim" do not count.
bool intersectCentred(Vec2 begin, Vec2 end, double radius, Vec2& hit) {
    if (begin == end) return false;
    if (detail::len(begin - end) < detail::len(begin) - radius) return false;  // cannot reach the circle
    const double dx = end.x - begin.x;
    const double dy = end.y - begin.y;
    const double dr2 = dx * dx + dy * dy;
    const double det = begin.x * end.y - end.x * begin.y;
    double disc = radius * radius * dr2 - det * det;
    if (disc <= 0.0) return false;
    disc = std::sqrt(disc);
    const double xa = (det * dy + dx * disc) / dr2;
    const double xb = (det * dy - dx * disc) / dr2;
    const double ya = (-det * dx + std::fabs(dy) * disc) / dr2;
    const double yb = (-det * dx - std::fabs(dy) * disc) / dr2;
    Vec2 first = dy < 0 ? Vec2{xb, ya} : Vec2{xa, ya};
    Vec2 second = dy < 0 ? Vec2{xa, yb} : Vec2{xb, yb};
    const bool first_in = between(first, begin, end);
    const bool second_in = between(second, begin, end);
    if (!first_in && !second_in) return false;
    if (!first_in) {
        hit = second;
        second = first;
    } else if (!second_in) {
        hit = first;
    } else if (detail::len(begin - first) < detail::len(begin - second)) {
        hit = first;
    } else {
        hit = second;
        second = first;
    }
    if (hit == begin && !between(second, begin, end)) return false;  // tangent, moving away
    return true;
}

bool intersect(Vec2 begin, Vec2 end, const Circle& circle, Vec2& hit) {
    if (begin == end) return false;
    if (detail::len(begin - end) < detail::len(begin - circle.c) - circle.r) return false;
    if (!intersectCentred(begin - circle.c, end - circle.c, circle.r, hit)) return false;
    hit += circle.c;
    return true;
}

bool sameCircle(const Circle& a, const Circle& b) { return a.c == b.c && a.r == b.r; }

// The goal-post part of _inc, from the position before the move to pos + vel. Returns true if
// the object touched a post. Only called when the path comes near a goal line.
bool postHandling(const Model& model, Vec2& pos, Vec2& vel, double size, Rng& rng) {
    bool touched = false;
    Circle post = nearestPost(model, pos, size);
    // Started inside a post (moved or pushed there): push out radially, reverse the normal
    // velocity component.
    while (detail::len(pos - post.c) < post.r) {
        Vec2 diff = pos - post.c;
        if (diff == Vec2{}) {
            diff = Vec2::polar(post.r, rng.uniform(-std::numbers::pi, std::numbers::pi));
        } else {
            diff = withLength(diff, post.r);
        }
        pos = post.c + diff;
        while (detail::len(pos - post.c) < post.r) {
            diff = withLength(diff, detail::len(diff) * 1.01);
            pos = post.c + diff;
        }
        if (vel.x != 0.0 || vel.y != 0.0) vel = reflectAlong(vel, heading(post.c - pos));
        post = nearestPost(model, pos, size);
        touched = true;
    }
    Vec2 new_pos = pos + vel;
    Circle second_post = nearestPost(model, new_pos, size);
    Vec2 hit;
    bool second = false;
    for (;;) {
        if (pos == new_pos) break;
        if (!intersect(pos, new_pos, post, hit)) {
            if (sameCircle(post, second_post)) break;
            second = intersect(pos, new_pos, second_post, hit);
            if (!second) break;
        }
        pos = hit;
        const Vec2 rem0 = new_pos - pos;
        const Vec2 to_centre = (second ? second_post.c : post.c) - pos;
        // The server nudges by EPS at heading + 180 (radians, as written in the source).
        pos += Vec2::polar(kEps, heading(to_centre) + 180.0);
        const Vec2 rem = reflectAlong(rem0, heading(to_centre));
        new_pos = pos + rem;
        post = nearestPost(model, pos, size);
        second_post = nearestPost(model, new_pos, size);
        vel = Vec2::polar(detail::len(vel), heading(rem));  // elastic: keep the speed
        second = false;
        touched = true;
    }
    pos = new_pos;
    return touched;
}

// True when neither the start nor the end of the move comes within a post circle's reach in
// x, so no post code can fire (the fast path for the whole pitch but the goal mouths).
bool farFromPosts(Vec2 pos, Vec2 vel, double size) {
    const double limit = kPitchHalfLength - kGoalPostRadius - (kGoalPostRadius + size) - 1e-6;
    return std::fabs(pos.x) < limit && std::fabs(pos.x + vel.x) < limit;
}

// _inc steps a-h for any object; the angle commit (b) is done by the caller beforehand, which
// is equivalent as nothing in between reads the angles.
bool incObject(const Model& model, Vec2& pos, Vec2& vel, Vec2& accel, double max_a, double max_s,
               double rand, double weight, double size, double decay, Rng& rng) {
    if (accel.x != 0.0 || accel.y != 0.0) {
        const double a = detail::len(accel);
        if (a > max_a) accel *= max_a / a;
        vel += accel;
        const double s = detail::len(vel);
        if (s > max_s) vel *= max_s / s;
    }
    if (rand != 0.0) vel += polarNoise(rand * detail::len(vel), rng);
    if (model.wind_rand >= kEps) {
        const double speed = detail::len(vel);
        const double wr = model.wind_rand;
        const double div = weight * kWindWeight;
        const double wx = speed * (model.wind.x + rng.uniform(-wr, wr)) / div;
        const double wy = speed * (model.wind.y + rng.uniform(-wr, wr)) / div;
        vel += Vec2{wx, wy};
    }
    bool post = false;
    if (farFromPosts(pos, vel, size)) {
        pos += vel;
    } else {
        post = postHandling(model, pos, vel, size, rng);
    }
    vel *= decay;
    accel = {};
    return post;
}

}  // namespace

void moveBall(const Model& model, BallState& ball, Rng& rng) {
    const auto& sp = model.server;
    incObject(model, ball.pos, ball.vel, ball.accel, sp.ball_accel_max, sp.ball_speed_max, sp.ball_rand,
              sp.ball_weight, sp.ball_size, sp.ball_decay, rng);
}

void movePlayer(const Model& model, PlayerState& p, Rng& rng) {
    const auto& sp = model.server;
    const auto& type = model.type(p.type_index);
    // Player::maxAccel / maxSpeed: the slowness factor applies while y < 0 (before moving).
    const double slow = slownessFactor(model, p);
    // Player::updateAngle: the turn / turn_neck / dash rotation take effect now.
    p.body_rad = p.pending_body_rad;
    p.neck_rad = p.pending_neck_rad;
    p.collided_post = incObject(model, p.pos, p.vel, p.accel, sp.player_accel_max * slow,
                                type.player_speed_max * slow, playerRand(model, p), sp.player_weight,
                                type.player_size, type.player_decay, rng);
}

}  // namespace rc2d::physics::detail
