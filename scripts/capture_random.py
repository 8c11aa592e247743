#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Randomised noise-free physics traces from a real rcssserver 19, for `rc2d simcheck`.

Every scenario class runs in a server of its own (synchronous mode, offline trainer, all the
noise-free options, see scripts/lib/rcss_session.py) and is written to OUT/<class>.jsonl in the
tests/data/physics record format, with OUT/<class>.meta.json (server command line, seed, ...)
and OUT/<class>_player_handshake.txt next to it, which is what `rc2d simcheck --trace` reads.

Case i of class C is drawn from random.Random("SEED:C:i") alone, so a case does not change when
--cases or --only change. Cases whose outcome the server draws at random (tackle success,
catches in the stretched catch box) are not generated: tackles are either almost certain to
succeed (failure probability below 5e-4) or certain to fail, catches are inside the
unstretched box or outside the stretched one.

Usage:
  scripts/capture_random.py --out DIR [--seed N] [--cases N] [--only CLASS,...]
                            [--server PATH] [--port P] [--type-seed N] [--max-records N]
  scripts/capture_random.py --list

The server: --server PATH, else $RCSSSERVER, else `rcssserver` on PATH (a lib/ directory next
to its bin/ goes on LD_LIBRARY_PATH). Ports P, P+1, P+2 (default 17100). The server is stopped
by process group on every exit, Ctrl-C included. Ends with the coverage per class.
"""
import argparse
import collections
import json
import math
import os
import random
import signal
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import rcss_session as rs  # noqa: E402

RIG = "scripts/capture_random.py 1"
POST_R = 0.06          # ServerParam::goalPostRadius() (not in server_param)
HALF_L, HALF_W = 52.5, 34.0
CLAMP_X, CLAMP_Y = 57.5, 39.0      # pitch + 5 m margin
PEN_X = -HALF_L + 16.5             # left penalty area: x <= -36, |y| <= 20.16 (+ ball size)
PEN_Y = 40.32 / 2
TACKLE_SURE = 5e-4     # a tackle counts as certain below this failure probability


# ---------------------------------------------------------------------------------------------
# small geometry helpers

def polar(r, deg):
    a = math.radians(deg)
    return r * math.cos(a), r * math.sin(a)


def rotate(x, y, deg):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return x * c - y * s, x * s + y * c


def norm_deg(d):
    d = math.fmod(d, 360.0)
    if d > 180.0:
        d -= 360.0
    if d < -180.0:
        d += 360.0
    return d


def q(v, nd=4):
    """Rounds what the trainer sets so that the literal stays short and exact as sent."""
    v = round(v, nd)
    return 0.0 if v == 0 else v


def rand_vel(r, vmax, vmin=0.0):
    s = r.uniform(vmin, vmax)
    vx, vy = polar(s, r.uniform(-180, 180))
    return q(vx), q(vy)


def pick_power(r, lo, hi, extremes):
    if r.random() < 0.15:
        return r.choice(extremes)
    return q(r.uniform(lo, hi), 2)


def pick_dir(r, extremes=(0, 90, -90, 180, -180, 45.5, 12.4, 200, -250)):
    if r.random() < 0.12:
        return r.choice(extremes)
    return q(r.uniform(-180, 180), 2)


def num(v):
    return rs.literal(v)


def anchor(s):
    """Trainer moves that put the ball and the player exactly where the last fullstate printed
    them. Used before a kick or tackle in a chain: those act on the positions and would
    otherwise inherit the 6-digit print rounding of the player's position, which simcheck's
    ball tolerance does not allow for."""
    me, b = s.mine(), s.fs["ball"]
    return {"ball": (b["x"], b["y"], b["vx"], b["vy"]),
            "me": (me["x"], me["y"], me["body"], me["vx"], me["vy"])}


# ---------------------------------------------------------------------------------------------
# per-class context

class Ctx:
    """What a case generator needs: the session, the handshake numbers and the output."""

    def __init__(self, cls, sess, seed):
        self.cls, self.s, self.seed = cls, sess, seed
        sp = sess.server_param
        self.sp = {k: float(v) for k, v in sp.items() if _float_ok(v)}
        self.ball_size = self.sp.get("ball_size", 0.085)
        self.records = []
        self.tags = collections.Counter()
        self.types_seen = set()
        perm = list(range(len(sess.types)))
        random.Random("%s:%s:types" % (seed, cls)).shuffle(perm)
        self.type_order = perm
        self.tackle_free_at = 0     # server time from which no tackle freeze is left
        self.last_ball = (0.0, 0.0)

    # player type numbers
    def t(self, ptype, key):
        return self.s.types[ptype][key]

    def size(self, ptype):
        return self.t(ptype, "player_size")

    def kickable(self, ptype):
        return self.size(ptype) + self.ball_size + self.t(ptype, "kickable_margin")

    def touch(self, ptype):
        return self.size(ptype) + self.ball_size

    def type_for(self, idx, r):
        """All 18 types in a shuffled order first, then uniformly at random."""
        if idx < len(self.type_order):
            return self.type_order[idx]
        return r.randrange(len(self.type_order))

    def now(self):
        return self.s.fs["time"]

    def wait_tackle_freeze(self):
        n = self.tackle_free_at - self.now()
        if n > 0:
            self.s.idle(n)

    def note_tackle(self):
        self.tackle_free_at = self.now() + int(self.sp.get("tackle_cycles", 10)) + 1


def _float_ok(v):
    try:
        float(v)
        return True
    except ValueError:
        return False


def tackle_pfail(ctx, rel_x, rel_y, foul):
    """Failure probability of Player::tackle for the ball at (rel_x, rel_y) in the body frame;
    >= 1 means a certain failure (also when tackle_dist for that side is 0)."""
    sp = ctx.sp
    dist = sp.get("tackle_dist", 2.0) if rel_x > 0 else sp.get("tackle_back_dist", 0.0)
    if abs(dist) <= 1e-5:
        return float("inf")
    e = sp.get("foul_exponent", 10.0) if foul else sp.get("tackle_exponent", 6.0)
    return (abs(rel_x) / dist) ** e + (abs(rel_y) / sp.get("tackle_width", 1.25)) ** e


def body_frame(px, py, body, bx, by):
    return rotate(bx - px, by - py, -body)


def far_ball(r, px, py, min_dist=15.0):
    """A parking spot for a ball that must not take part (at rest, inside |x|<45, |y|<30)."""
    while True:
        bx, by = q(r.uniform(-45, 45), 2), q(r.uniform(-30, 30), 2)
        if math.hypot(bx - px, by - py) >= min_dist:
            return (bx, by, 0.0, 0.0)


def rand_spot(r, xmax=40.0, ymax=25.0):
    return q(r.uniform(-xmax, xmax), 3), q(r.uniform(-ymax, ymax), 3)


def dash_cmd(r, p_lo=-120, p_hi=120):
    u = r.random()
    p = pick_power(r, p_lo, p_hi, (100, -100, 0, 150, -150, 0.001, 100.0001))
    if u < 0.1:
        return "(dash %s)" % num(p)
    if u < 0.2:
        return "(dash (l %s %s) (r %s %s))" % (num(p), num(pick_dir(r)),
                                              num(pick_power(r, p_lo, p_hi, (100, 0))),
                                              num(pick_dir(r)))
    return "(dash %s %s)" % (num(p), num(pick_dir(r)))


def neck_cmd(r):
    return "(turn_neck %s)" % num(pick_dir(r, (90, -90, 180, -180, 0, 250)))


# ---------------------------------------------------------------------------------------------
# scenario classes: each generator runs one case and appends its records to ctx.records

def case_kick(ctx, r, idx):
    s = ctx.s
    T = ctx.type_for(idx, r)
    s.set_type(T)
    px, py = rand_spot(r)
    body = q(r.uniform(-180, 180), 2)
    pv = (0.0, 0.0) if r.random() < 0.5 else rand_vel(r, 0.6 * ctx.t(T, "player_speed_max"))
    inside = r.random() < 0.85
    lo, ka = ctx.touch(T) + 0.005, ctx.kickable(T)
    d = r.uniform(lo, ka - 0.001) if inside else r.uniform(ka + 0.005, ka + 0.4)
    rel = r.uniform(-180, 180)
    bx, by = polar(d, body + rel)
    bv = (0.0, 0.0) if r.random() < 0.4 else rand_vel(r, 2.7)
    power = pick_power(r, -110, 160, (100, -100, 0, 150, 0.01))
    kdir = pick_dir(r)
    cmds = ["(kick %s %s)" % (num(power), num(kdir))]
    if r.random() < 0.15:
        cmds.append(neck_cmd(r))
    name = "kick%03d_t%d_%s" % (idx, T, "in" if inside else "out")
    ctx.tags["inside" if inside else "outside"] += 1
    ctx.tags["ball_moving" if bv != (0.0, 0.0) else "ball_still"] += 1
    recs = [s.play("kick", name, 0, cmds, recover=True, ball=(q(px + bx), q(py + by)) + bv,
                   me=(px, py, body) + pv,
                   params={"type": T, "dist": round(d, 4), "rel_dir": round(rel, 2)})]
    for k in (1, 2):
        cmd, setup = [], {}
        if k == 1 and r.random() < 0.25:
            cmd = ["(kick %s %s)" % (num(pick_power(r, -50, 110, (100,))), num(pick_dir(r)))]
            setup = anchor(s)
            ctx.tags["second_kick"] += 1
        recs.append(s.play("kick", name, k, cmd, **setup))
    return recs


def case_dash(ctx, r, idx):
    s = ctx.s
    T = ctx.type_for(idx, r)
    s.set_type(T)
    px, py = rand_spot(r)
    body = q(r.uniform(-180, 180), 2)
    vmax = ctx.t(T, "player_speed_max")
    pv = (0.0, 0.0) if r.random() < 0.4 else rand_vel(r, 1.1 * vmax)
    name = "dash%03d_t%d" % (idx, T)
    recs = []
    n = r.randint(1, 4)
    recover = r.random() < 0.8
    for k in range(n):
        cmds = [dash_cmd(r)]
        if r.random() < 0.1:
            cmds.append(neck_cmd(r))
        ctx.tags["bipedal" if "(l " in cmds[0] else ("one_arg" if cmds[0].count(" ") == 1
                                                     else "power_dir")] += 1
        if k == 0:
            recs.append(s.play("dash", name, 0, cmds, recover=recover, ball=far_ball(r, px, py),
                               me=(px, py, body) + pv, params={"type": T}))
        else:
            recs.append(s.play("dash", name, k, cmds))
    return recs


def case_turn(ctx, r, idx):
    s = ctx.s
    T = ctx.type_for(idx, r)
    s.set_type(T)
    px, py = rand_spot(r)
    body = q(r.uniform(-180, 180), 2)
    vmax = ctx.t(T, "player_speed_max")
    pv = (0.0, 0.0) if r.random() < 0.2 else rand_vel(r, 1.05 * vmax)
    name = "turn%03d_t%d" % (idx, T)
    recs = []
    for k in range(r.randint(1, 3)):
        u = r.random()
        cmds = []
        if u < 0.9:
            cmds.append("(turn %s)" % num(pick_dir(r, (180, -180, 0, 360, -360, 0.01, 250))))
        if u >= 0.9 or r.random() < 0.35:
            cmds.append(neck_cmd(r))
        ctx.tags["turn+neck" if len(cmds) == 2 else cmds[0][1:cmds[0].index(" ")]] += 1
        if k == 0:
            recs.append(s.play("turn", name, 0, cmds, recover=True, ball=far_ball(r, px, py),
                               me=(px, py, body) + pv, params={"type": T}))
        else:
            recs.append(s.play("turn", name, k, cmds))
    return recs


def case_tackle(ctx, r, idx):
    s = ctx.s
    ctx.wait_tackle_freeze()
    T = ctx.type_for(idx, r)
    s.set_type(T)
    To = r.randrange(len(s.types))
    s.set_type(To, side="r")
    px, py = rand_spot(r, 35, 22)
    body = q(r.uniform(-180, 180), 2)
    pv = (0.0, 0.0) if r.random() < 0.6 else rand_vel(r, 0.5)
    u = r.random()
    flag = "on" if u < 0.45 else ("off" if u < 0.55 else None)
    opp_kickable = (flag == "on" and r.random() < 0.75) or (flag != "on" and r.random() < 0.15)
    foul = flag == "on" and opp_kickable
    sure = r.random() < 0.6
    # the ball in the body frame
    for _ in range(10000):
        if sure:
            e = ctx.sp.get("foul_exponent", 10) if foul else ctx.sp.get("tackle_exponent", 6)
            k = TACKLE_SURE ** (1.0 / e)
            rx = r.uniform(0.0, ctx.sp.get("tackle_dist", 2.0) * k)
            ry = r.uniform(-1, 1) * ctx.sp.get("tackle_width", 1.25) * k
        else:
            rx, ry = r.uniform(-2.0, 3.0), r.uniform(-2.0, 2.0)
        pf = tackle_pfail(ctx, rx, ry, foul)
        if math.hypot(rx, ry) < ctx.touch(T) + 0.01:
            continue
        if (sure and pf < TACKLE_SURE) or (not sure and pf >= 1.0):
            break
    else:
        raise rs.RigError("no tackle position found")
    wx, wy = rotate(rx, ry, body)
    bx, by = q(px + wx), q(py + wy)
    bv = (0.0, 0.0) if r.random() < 0.5 else rand_vel(r, 2.0)
    them = None
    if opp_kickable:
        for _ in range(10000):
            d = r.uniform(ctx.touch(To) + 0.02, ctx.kickable(To) - 0.02)
            ox, oy = polar(d, r.uniform(-180, 180))
            ox, oy = q(bx + ox), q(by + oy)
            if math.hypot(ox - px, oy - py) > ctx.size(T) + ctx.size(To) + 0.05:
                break
        else:
            raise rs.RigError("no opponent position found")
        them = (ox, oy, q(r.uniform(-180, 180), 2), 0.0, 0.0)
    else:
        them = rs.PARK_THEM
    arg = pick_dir(r, (0, 180, -180, 90, -90, 360))
    cmd = "(tackle %s%s)" % (num(arg), " " + flag if flag else "")
    outcome = "success" if sure else "fail"
    ctx.tags["%s%s" % (outcome, "_foul" if foul else "")] += 1
    ctx.tags["flag_" + (flag or "none")] += 1
    name = "tackle%03d_t%d_%s%s" % (idx, T, outcome, "_foul" if foul else "")
    recs = [s.play("tackle", name, 0, [cmd], recover=True, park=True, ball=(bx, by) + bv,
                   me=(px, py, body) + pv, them=them,
                   params={"type": T, "opp_type": To, "rel": [round(rx, 4), round(ry, 4)],
                           "pfail": pf if pf != float("inf") else "inf", "foul": foul})]
    ctx.note_tackle()
    for k in (1, 2):
        recs.append(s.play("tackle", name, k, []))
    return recs


def catch_box_test(ctx, T, rel_x, rel_y, body, cdir):
    """'in' (certain catch), 'out' (certain miss) or None (random: stretched part of the box,
    or within 2 mm of an edge)."""
    L = ctx.sp.get("catchable_area_l", 1.2)
    W = ctx.sp.get("catchable_area_w", 1.0)
    st = ctx.t(T, "catchable_area_l_stretch")
    lmax, lmin = L * st, L * (2.0 - st)
    lo, hi = ctx.sp.get("min_catch_angle", -90), ctx.sp.get("max_catch_angle", 90)
    ang = body + min(max(cdir, lo), hi)     # NormalizeCatchAngle clamps, it does not wrap
    x, y = rotate(rel_x, rel_y, -ang)
    m = 0.002
    if abs(y) > W / 2 + m or x < -m or x > lmax + m:
        return "out"
    if abs(y) < W / 2 - m and m < x < lmin - m:
        return "in"
    return None


def case_catch(ctx, r, idx):
    s = ctx.s
    # Wait out the catch ban in play_on: in a stoppage mode (catch fault, ...) the clock stands
    # still, and a replay that counts the ban down by the cycle numbers would not see the wait.
    s.trainer("(change_mode play_on)")
    s.trainer("(move (ball) 0 0 0 0 0)")
    s.idle(int(ctx.sp.get("catch_ban_cycle", 5)) + 1)
    T = ctx.type_for(idx, r)
    s.set_type(T)
    if not s.is_goalie():
        raise rs.RigError("the player is no longer a goalie after change_player_type")
    in_area = r.random() < 0.6
    edge = r.random() < 0.15
    for _ in range(10000):
        if in_area:
            gx, gy = r.uniform(-51.5, PEN_X - 0.8), r.uniform(-PEN_Y + 0.8, PEN_Y - 0.8)
        else:
            gx, gy = r.uniform(PEN_X + 1.5, 30.0), r.uniform(-30.0, 30.0)
        if edge:
            gx = PEN_X + r.uniform(-1.5, 1.5)
        body = r.uniform(-180, 180)
        d = r.uniform(ctx.touch(T) + 0.01, 1.5 if r.random() < 0.75 else 2.5)
        bdir = r.uniform(-180, 180)
        rx, ry = polar(d, bdir)
        if r.random() < 0.8:
            cdir = norm_deg(bdir - body + r.gauss(0, 12))
        else:
            cdir = r.uniform(-200, 200)
        gx, gy, body, cdir = q(gx, 3), q(gy, 3), q(body, 2), q(cdir, 2)
        bx, by = q(gx + rx), q(gy + ry)
        res = catch_box_test(ctx, T, bx - gx, by - gy, body, cdir)
        ball_in = (bx <= PEN_X + ctx.ball_size and abs(by) <= PEN_Y + ctx.ball_size)
        if res is not None and abs(bx - (PEN_X + ctx.ball_size)) > 0.01:
            break
    else:
        raise rs.RigError("no catch position found")
    bv = (0.0, 0.0) if r.random() < 0.5 else rand_vel(r, 2.0)
    ctx.tags["%s_%s" % ("area" if ball_in else "outside", "catch" if res == "in" else "miss")] += 1
    name = "catch%03d_t%d_%s_%s" % (idx, T, "area" if ball_in else "outside", res)
    recs = [s.play("catch", name, 0, ["(catch %s)" % num(cdir)], pre=["(change_mode play_on)"],
                   recover=True, ball=(bx, by) + bv, me=(gx, gy, body, 0.0, 0.0),
                   params={"type": T, "box": res, "ball_in_penalty_area": ball_in})]
    for k in range(1, r.randint(3, 5) + 1):
        u = r.random()
        if u < 0.4:
            cmd = []
        elif u < 0.55:
            cmd = ["(turn %s)" % num(pick_dir(r))]
        elif u < 0.7:
            cmd = [dash_cmd(r, 0, 100)]
        elif u < 0.85:
            cmd = ["(kick %s %s)" % (num(pick_power(r, 10, 100, (100,))), num(pick_dir(r)))]
            if s.fs["pmode"] == "play_on":    # ball not held: start from exact values
                recs.append(s.play("catch", name, k, cmd, **anchor(s)))
                ctx.tags["follow_kick"] += 1
                continue
        elif u < 0.9:
            cmd = ["(catch %s)" % num(pick_dir(r))]
        else:
            me = s.mine()
            cmd = ["(move %s %s)" % (num(q(me["x"] + r.uniform(-1.5, 1.5), 2)),
                                     num(q(me["y"] + r.uniform(-1.5, 1.5), 2)))]
        if cmd:
            ctx.tags["follow_" + cmd[0][1:cmd[0].index(" ")]] += 1
        recs.append(s.play("catch", name, k, cmd))
    return recs


def case_collide_ball(ctx, r, idx):
    s = ctx.s
    T = ctx.type_for(idx, r)
    s.set_type(T)
    R = ctx.touch(T)
    px, py = rand_spot(r, 35, 22)
    body = q(r.uniform(-180, 180), 2)
    u = r.random()
    dash = []
    if u < 0.35:
        kind = "ball_into_player"
        th = r.uniform(-180, 180)
        dist = r.uniform(1.0, 6.0)
        b = r.uniform(-1.1, 1.1) * R
        sx, sy = polar(dist, th)
        ox, oy = polar(b, th + 90)
        speed = r.uniform(0.5, 3.0)
        bvx, bvy = polar(speed, th + 180)
        ball = (q(px + sx + ox), q(py + sy + oy), q(bvx), q(bvy))
        pv = (0.0, 0.0) if r.random() < 0.6 else rand_vel(r, 0.5)
    elif u < 0.7:
        kind = "player_into_ball"
        th = r.uniform(-180, 180)
        dist = r.uniform(R + 0.1, 3.0)
        bx, by = px, py
        sx, sy = polar(dist, th)
        px, py = q(bx + sx, 3), q(by + sy, 3)
        body = q(norm_deg(th + 180 + r.gauss(0, 8)), 2)
        ball = (bx, by) + ((0.0, 0.0) if r.random() < 0.6 else rand_vel(r, 0.6))
        pv = (0.0, 0.0) if r.random() < 0.5 else tuple(q(c) for c in polar(r.uniform(0, 0.8), body))
        dash = ["(dash %s)" % num(q(r.uniform(40, 100), 1))]
    elif u < 0.85:
        kind = "head_on"
        th = r.uniform(-180, 180)
        dist = r.uniform(R + 0.5, 4.0)
        sx, sy = polar(dist, th)
        bvx, bvy = polar(r.uniform(0.5, 2.5), th + 180 + r.gauss(0, 5))
        ball = (q(px + sx), q(py + sy), q(bvx), q(bvy))
        pv = tuple(q(c) for c in polar(r.uniform(0.2, 0.9), th + r.gauss(0, 5)))
    else:
        kind = "overlap"
        sx, sy = polar(r.uniform(0.0, R - 0.01), r.uniform(-180, 180))
        ball = (q(px + sx), q(py + sy)) + ((0.0, 0.0) if r.random() < 0.5 else rand_vel(r, 1.0))
        pv = (0.0, 0.0) if r.random() < 0.5 else rand_vel(r, 0.5)
    ctx.tags[kind] += 1
    name = "cball%03d_t%d_%s" % (idx, T, kind)
    recs = [s.play("collide_ball", name, 0, dash, recover=True, ball=ball, me=(px, py, body) + pv,
                   params={"type": T})]
    for k in range(1, 6):
        recs.append(s.play("collide_ball", name, k, dash if dash and r.random() < 0.8 else []))
    return recs


def case_collide_player(ctx, r, idx):
    s = ctx.s
    T = ctx.type_for(idx, r)
    To = r.randrange(len(s.types))
    s.set_type(T)
    s.set_type(To, side="r")
    R = ctx.size(T) + ctx.size(To)
    px, py = rand_spot(r, 35, 22)
    th = r.uniform(-180, 180)          # direction from me to them
    u = r.random()
    dash = []
    ball = far_ball(r, px, py)
    pv, ov = (0.0, 0.0), (0.0, 0.0)
    body = q(norm_deg(th + r.gauss(0, 10)), 2)
    obody = q(r.uniform(-180, 180), 2)
    if u < 0.3:
        kind = "dash_into"
        dist = r.uniform(R + 0.1, 3.0)
        b = r.uniform(-1.1, 1.1) * R
        dash = ["(dash %s)" % num(q(r.uniform(50, 100), 1))]
        pv = (0.0, 0.0) if r.random() < 0.5 else tuple(q(c) for c in polar(r.uniform(0, 0.8), body))
    elif u < 0.55:
        kind = "both_moving"
        dist = r.uniform(R + 0.2, 3.0)
        b = r.uniform(-1.1, 1.1) * R
        pv = tuple(q(c) for c in polar(r.uniform(0.2, 1.0), th + r.gauss(0, 5)))
        ov = tuple(q(c) for c in polar(r.uniform(0.2, 1.0), th + 180 + r.gauss(0, 5)))
    elif u < 0.7:
        kind = "they_run_into_me"
        dist = r.uniform(R + 0.1, 2.5)
        b = r.uniform(-1.1, 1.1) * R
        ov = tuple(q(c) for c in polar(r.uniform(0.3, 1.05), th + 180))
    elif u < 0.85:
        kind = "overlap"
        dist = r.uniform(0.0, R - 0.01)
        b = 0.0
        pv = (0.0, 0.0) if r.random() < 0.5 else rand_vel(r, 0.5)
    else:
        kind = "three_body"
        dist = r.uniform(R + 0.3, 2.0)
        b = r.uniform(-0.5, 0.5) * R
        dash = ["(dash %s)" % num(q(r.uniform(50, 100), 1))]
    sx, sy = polar(dist, th)
    ox, oy = polar(b, th + 90)
    qx, qy = q(px + sx + ox, 3), q(py + sy + oy, 3)
    if kind == "three_body":
        f = r.uniform(0.3, 0.7)
        bx, by = px + f * (qx - px), py + f * (qy - py)
        ball = (q(bx + r.uniform(-0.1, 0.1)), q(by + r.uniform(-0.1, 0.1)), 0.0, 0.0)
        if (math.hypot(ball[0] - px, ball[1] - py) < ctx.touch(T) + 0.01
                or math.hypot(ball[0] - qx, ball[1] - qy) < ctx.touch(To) + 0.01):
            ball = (q(px + sx * 0.5 + polar(1.0, th + 90)[0]),
                    q(py + sy * 0.5 + polar(1.0, th + 90)[1]), 0.0, 0.0)
    ctx.tags[kind] += 1
    name = "cplayer%03d_t%d_t%d_%s" % (idx, T, To, kind)
    recs = [s.play("collide_player", name, 0, dash, recover=True, park=True, ball=ball,
                   me=(px, py, body) + pv, them=(qx, qy, obody) + ov,
                   params={"type": T, "opp_type": To})]
    for k in range(1, 5):
        recs.append(s.play("collide_player", name, k, dash if dash and r.random() < 0.8 else []))
    return recs


def post_centres(ctx):
    gw = ctx.sp.get("goal_width", 14.02)
    out = []
    for sx in (1, -1):
        for sy in (1, -1):
            out.append((sx * (HALF_L - POST_R), sy * (gw / 2 + POST_R)))
    return out


def case_post(ctx, r, idx):
    s = ctx.s
    T = ctx.type_for(idx, r)
    s.set_type(T)
    cx, cy = r.choice(post_centres(ctx))
    th = r.uniform(-180, 180)      # from the post to the object's start: every side
    inside = r.random() < 0.1
    obj = "ball" if r.random() < 0.6 else "player"
    dash = []
    if obj == "ball":
        R = POST_R + ctx.ball_size
        speed = r.uniform(0.3, 3.0)
        if inside:
            sx, sy = polar(r.uniform(0.0, 0.95 * R), th)
            vx, vy = rand_vel(r, 2.0)
        else:
            dist = R + r.uniform(0.1, 2.5) * speed
            sx, sy = polar(dist, th)
            ox, oy = polar(r.uniform(-1.1, 1.1) * R, th + 90)
            sx, sy = sx + ox, sy + oy
            vx, vy = polar(speed, th + 180)
        ball = (q(cx + sx), q(cy + sy), q(vx), q(vy))
        me = (-40.0, 30.0, 0.0, 0.0, 0.0)
    else:
        R = POST_R + ctx.size(T)
        if inside:
            sx, sy = polar(r.uniform(0.0, 0.95 * R), th)
            pv = rand_vel(r, 0.6)
            body = q(r.uniform(-180, 180), 2)
        else:
            # aimed so that nearly every case touches the post: dash and start velocity both
            # along the body, offset across 90 % of the contact width
            dist = R + r.uniform(0.05, 1.5)
            sx, sy = polar(dist, th)
            ox, oy = polar(r.uniform(-0.9, 0.9) * R, th + 90)
            sx, sy = sx + ox, sy + oy
            body = q(norm_deg(th + 180 + r.gauss(0, 2)), 2)
            pv = tuple(q(c) for c in polar(r.uniform(0.0, 0.8), body))
        me = (q(cx + sx), q(cy + sy), body) + pv
        ball = (0.0, -30.0, 0.0, 0.0)
        if r.random() < 0.8:
            dash = ["(dash %s)" % num(q(r.uniform(40, 100), 1))]
    side = ("r" if cx > 0 else "l") + ("b" if cy > 0 else "t")
    ctx.tags["%s_%s" % (obj, "inside" if inside else "approach")] += 1
    ctx.tags["post_" + side] += 1
    name = "post%03d_t%d_%s_%s_%s" % (idx, T, obj, side, "inside" if inside else "from%d" % th)
    recs = [s.play("post", name, 0, dash, recover=True, ball=ball, me=me,
                   params={"type": T, "post": [round(cx, 4), round(cy, 4)],
                           "from_deg": round(th, 2)})]
    # Every later cycle starts from trainer-set values too: the reflection at a post turns the
    # velocity by an angle that the 6-digit rounding of the position would already change by
    # more than simcheck's velocity tolerance.
    for k in range(1, 6):
        recs.append(s.play("post", name, k, dash, **anchor(s)))
    return recs


def new_ball_spot(ctx, r):
    """A resting ball in play, at least 3.5 m from the previous one (so that the ball-stuck
    referee's counter starts again)."""
    while True:
        bx, by = q(r.uniform(-30, 30), 2), q(r.uniform(-20, 20), 2)
        if math.hypot(bx - ctx.last_ball[0], by - ctx.last_ball[1]) > 3.5:
            ctx.last_ball = (bx, by)
            return bx, by


def case_clamp(ctx, r, idx):
    s = ctx.s
    T = ctx.type_for(idx, r)
    s.set_type(T)
    vmax = ctx.t(T, "player_speed_max")
    where = r.choice(["+x", "-x", "+y", "-y", "corner"])
    out = r.random() < 0.2
    off = -r.uniform(0.0, 1.5) if out else r.uniform(0.0, 2.0)   # distance inside the box
    if where in ("+x", "-x"):
        sx = 1 if where == "+x" else -1
        px, py = sx * (CLAMP_X - off), r.uniform(-CLAMP_Y + 2, CLAMP_Y - 2)
        outward = 0.0 if sx > 0 else 180.0
    elif where in ("+y", "-y"):
        sy = 1 if where == "+y" else -1
        px, py = r.uniform(-CLAMP_X + 2, CLAMP_X - 2), sy * (CLAMP_Y - off)
        outward = 90.0 if sy > 0 else -90.0
    else:
        sx, sy = r.choice((1, -1)), r.choice((1, -1))
        px, py = sx * (CLAMP_X - off), sy * (CLAMP_Y - r.uniform(-0.5, 2.0))
        outward = math.degrees(math.atan2(sy, sx))
    vel = polar(r.uniform(0.0, vmax), outward + r.uniform(-80, 80))
    body = q(norm_deg(outward + r.uniform(-90, 90)), 2)
    bx, by = new_ball_spot(ctx, r)
    recs = []
    name = "clamp%03d_t%d_player_%s%s" % (idx, T, where, "_out" if out else "")
    ctx.tags["player_" + where] += 1
    for k in range(4):
        cmds = []
        if r.random() < 0.8:
            cmds = ["(dash %s %s)" % (num(q(r.uniform(20, 100), 1)),
                                      num(q(r.uniform(-60, 60), 1)))]
        if k == 0:
            recs.append(s.play("clamp", name, 0, cmds, pre=["(change_mode play_on)"],
                               recover=True, ball=(bx, by, 0.0, 0.0),
                               me=(q(px, 3), q(py, 3), body, q(vel[0]), q(vel[1])),
                               params={"type": T, "edge": where, "placed_outside": out}))
        else:
            recs.append(s.play("clamp", name, k, cmds))
    return recs


def case_ball_out(ctx, r, idx):
    """The ball leaving the field over a touch line or a goal line (wide of the goal), with
    the referees: kick-in, corner, goal kick or drop ball and where the ball is placed."""
    s = ctx.s
    T = ctx.type_for(idx, r)
    s.set_type(T)
    line = r.choice(["+y", "-y", "+x", "-x"])
    speed = r.uniform(0.5, 3.0)
    inside = r.uniform(0.3, 4.0)
    if line in ("+y", "-y"):
        sy = 1 if line == "+y" else -1
        bx, by = r.uniform(-45, 45), sy * (HALF_W - inside)
        ang = (90.0 if sy > 0 else -90.0) + r.uniform(-60, 60)
    else:
        sx = 1 if line == "+x" else -1
        by = r.choice((1, -1)) * r.uniform(9.5, 30.0)     # wide of the goal mouth
        bx = sx * (HALF_L - inside)
        ang = (0.0 if sx > 0 else 180.0) + r.uniform(-50, 50)
    bv = polar(speed, ang)
    # the player well away from where the ball leaves (a set play would clear it away)
    px, py = (-bx * 0.5, -by * 0.5)
    ctx.last_ball = (bx, by)
    name = "ballout%03d_t%d_%s" % (idx, T, line)
    ctx.tags["line_" + line] += 1
    recs = [s.play("ball_out", name, 0, [], pre=["(change_mode play_on)"], recover=True,
                   ball=(q(bx), q(by), q(bv[0]), q(bv[1])),
                   me=(q(px, 3), q(py, 3), 0.0, 0.0, 0.0), params={"type": T, "line": line})]
    for k in range(1, 5):
        recs.append(s.play("ball_out", name, k, []))
    modes = sorted(set(rc["pmode_after"] for rc in recs) - {"play_on"})
    for m in modes:
        ctx.tags[m] += 1
    return recs


def case_stamina(ctx, r, idx):
    """Unrecorded dashing down to a random point of the stamina curve (stamina, effort,
    recovery, and, for the long gaps, the capacity down to 0), then 6 recorded cycles."""
    s = ctx.s
    T = ctx.type_for(idx, r)
    s.set_type(T)
    # 0-400 cycles cover full stamina to exhaustion (dash 100 empties 8000 in ~150 cycles);
    # the long gaps bring recovery to its minimum and the capacity down to 0 (~5000 cycles).
    gap = r.randint(0, 400) if r.random() < 0.55 else r.randint(400, 6000)
    p_gap = q(r.uniform(60, 100) if r.random() < 0.8 else r.uniform(20, 60), 1)
    s.trainer("(recover)")
    s.trainer("(move (ball) 0 -30 0 0 0)")
    s.trainer("(move (player TeamA 1) 0 10 0 0 0)")
    s.idle(1)
    fwd = True
    for _ in range(gap):
        x = s.mine()["x"]
        if fwd and x > 20:
            fwd = False
        elif not fwd and x < -20:
            fwd = True
        s.idle(1, ["(dash %s %s)" % (num(p_gap), "0" if fwd else "180")])
    st = s.mine()
    band = ("capacity_0" if st["capacity"] <= 0 else
            "exhausted" if st["stamina"] < 100 else
            "low" if st["stamina"] < 0.3 * 8000 else "high")
    ctx.tags[band] += 1
    if st["recovery"] < 1.0:
        ctx.tags["recovery<1"] += 1
    if st["effort"] < ctx.t(T, "effort_max"):
        ctx.tags["effort<max"] += 1
    name = "stamina%03d_t%d_gap%d_%s" % (idx, T, gap, band)
    recs = []
    for k in range(6):
        u = r.random()
        if u < 0.7:
            cmd = ["(dash %s %s)" % (num(pick_power(r, -20, 120, (100, 0))),
                                     num(r.choice((0, 180, q(r.uniform(-180, 180), 1)))))]
        elif u < 0.9:
            cmd = []
        else:
            cmd = ["(turn %s)" % num(pick_dir(r))]
        recs.append(s.play("stamina", name, k, cmd,
                           params={"type": T, "gap": gap, "gap_power": p_gap} if k == 0 else None))
    return recs


def case_types(ctx, r, idx):
    """A type profile: dashes up to speed, a turn at speed, a kick, the roll."""
    s = ctx.s
    T = ctx.type_for(idx, r)
    s.set_type(T)
    px, py = rand_spot(r, 30, 20)
    body = q(r.uniform(-180, 180), 2)
    ddir = 0 if r.random() < 0.5 else q(r.uniform(-180, 180), 1)
    name = "types%03d_t%d" % (idx, T)
    ctx.tags["type_%d" % T] += 1
    recs = [s.play("types", name, 0, ["(dash 100 %s)" % num(ddir)], recover=True,
                   ball=far_ball(r, px, py, 20.0), me=(px, py, body, 0.0, 0.0),
                   params={"type": T})]
    for k in range(1, 4):
        recs.append(s.play("types", name, k, ["(dash 100 %s)" % num(ddir)]))
    recs.append(s.play("types", name, 4, ["(turn %s)" % num(q(r.uniform(-180, 180), 1))]))
    me = s.mine()
    d = r.uniform(ctx.touch(T) + 0.01, ctx.kickable(T) - 0.01)
    bx, by = polar(d, me["body"] + r.uniform(-180, 180))
    recs.append(s.play("types", name, 5, ["(kick %s %s)" % (num(q(r.uniform(30, 100), 1)),
                                                           num(q(r.uniform(-180, 180), 1)))],
                       ball=(q(me["x"] + bx), q(me["y"] + by), 0.0, 0.0),
                       me=anchor(s)["me"]))
    for k in (6, 7):
        recs.append(s.play("types", name, k, []))
    return recs


def case_mix(ctx, r, idx):
    """Random command sequences from random states with the ball near."""
    s = ctx.s
    ctx.wait_tackle_freeze()
    T = ctx.type_for(idx, r)
    s.set_type(T)
    px, py = rand_spot(r, 35, 22)
    body = q(r.uniform(-180, 180), 2)
    pv = (0.0, 0.0) if r.random() < 0.4 else rand_vel(r, ctx.t(T, "player_speed_max"))
    if r.random() < 0.7:
        bx, by = polar(r.uniform(ctx.touch(T) + 0.01, 3.0), r.uniform(-180, 180))
        ball = (q(px + bx), q(py + by)) + ((0.0, 0.0) if r.random() < 0.5 else rand_vel(r, 2.0))
    else:
        ball = far_ball(r, px, py, 10.0)
    name = "mix%03d_t%d" % (idx, T)
    recs = []
    for k in range(r.randint(3, 6)):
        me, b = s.mine(), s.fs["ball"]
        if k == 0:
            me = dict(me, x=px, y=py, body=body)
            b = dict(b, x=ball[0], y=ball[1])
        rx, ry = body_frame(me["x"], me["y"], me["body"], b["x"], b["y"])
        dist = math.hypot(rx, ry)
        u = r.random()
        cmds = []
        if u < 0.3:
            cmds.append(dash_cmd(r))
        elif u < 0.5:
            cmds.append("(turn %s)" % num(pick_dir(r)))
        elif u < 0.75:
            cmds.append("(kick %s %s)" % (num(pick_power(r, -20, 120, (100,))), num(pick_dir(r))))
        elif u < 0.85:
            pf = tackle_pfail(ctx, rx, ry, False)
            if dist > ctx.touch(T) and (pf < TACKLE_SURE or pf >= 1.5):
                cmds.append("(tackle %s)" % num(pick_dir(r)))
                ctx.note_tackle()
        elif u < 0.88:
            cmds.append("(catch %s)" % num(pick_dir(r)))   # not a goalie: ignored
        if r.random() < 0.3:
            cmds.append(neck_cmd(r))
        if cmds and r.random() < 0.1:
            cmds.append(r.choice(["(turn 30)", "(dash 100)", "(kick 100 0)"]))  # ignored
        for c in cmds:
            ctx.tags[c[1:].split(" ")[0].rstrip(")")] += 1
        if k == 0:
            recs.append(s.play("mix", name, 0, cmds, recover=r.random() < 0.7, ball=ball,
                               me=(px, py, body) + pv, params={"type": T}))
        elif cmds and cmds[0].startswith(("(kick", "(tackle")):
            recs.append(s.play("mix", name, k, cmds, **anchor(s)))
        else:
            recs.append(s.play("mix", name, k, cmds))
    return recs


# name -> (generator, profile, goalie, opponent, description)
CLASSES = collections.OrderedDict([
    ("types", (case_types, "plain", False, False,
               "every player type: 4 dashes 100, a turn at speed, a kick, 2 cycles of roll")),
    ("kick", (case_kick, "plain", False, False,
              "kicks at every relative ball position (85 percent inside the kickable area), every "
              "power/direction, ball and player still or moving")),
    ("dash", (case_dash, "plain", False, False,
              "1-4 dashes: every power (negative, >100) and direction, 1-arg, bipedal")),
    ("turn", (case_turn, "plain", False, False,
              "1-3 turns at every speed and moment, with and without turn_neck")),
    ("tackle", (case_tackle, "plain", False, True,
                "tackles: near-certain success or certain failure, every direction, fouls "
                "(opponent TeamB 1 with the ball kickable)")),
    ("catch", (case_catch, "referee", True, False,
               "goalie catches from every direction and distance, in and out of the penalty "
               "area, then 3-5 cycles of goalie commands")),
    ("collide_ball", (case_collide_ball, "plain", False, False,
                      "player-ball collisions: ball into player, player dashing into ball, "
                      "head on, overlap at placement")),
    ("collide_player", (case_collide_player, "plain", False, True,
                        "player-player collisions with TeamB 1, incl. a three-body case")),
    ("post", (case_post, "plain", False, False,
              "ball-post and player-post collisions at the four posts from every side")),
    ("clamp", (case_clamp, "referee", False, False,
               "the players' field clamp (|x| <= 57.5, |y| <= 39), placed near or beyond it")),
    ("ball_out", (case_ball_out, "referee", False, False,
                  "the ball leaving the field (referee placement, mode change)")),
    ("stamina", (case_stamina, "plain", False, False,
                 "random points of the stamina curve down to exhaustion and capacity 0")),
    ("mix", (case_mix, "plain", False, False,
             "random command mix from random states, ball near")),
])


# ---------------------------------------------------------------------------------------------

def run_class(cls, args, binary, out_dir, coverage):
    gen, profile, goalie, opponent, _ = CLASSES[cls]
    t0 = time.monotonic()
    sess = rs.Session(binary, args.port, profile, goalie=goalie, opponent=opponent,
                      type_seed=args.type_seed,
                      anchor=profile == "plain" and not args.natural_chains)
    recs_out, ncases, retries, complete = [], 0, 0, False
    try:
        sess.start()
        ctx = Ctx(cls, sess, args.seed)
        for idx in range(args.cases):
            for attempt in range(4):
                r = random.Random("%s:%s:%d" % (args.seed, cls, idx))
                try:
                    recs = gen(ctx, r, idx)
                    break
                except rs.Desync as e:
                    retries += 1
                    rs.log("%s case %d: %s; again" % (cls, idx, e))
                    sess._sync()
            else:
                raise rs.RigError("%s case %d: out of step 4 times" % (cls, idx))
            if args.max_records and recs_out and len(recs_out) + len(recs) > args.max_records:
                break
            recs_out.extend(recs)
            ncases += 1
            ctx.types_seen.update(rc["before"]["player"]["type"] for rc in recs)
        complete = True
    finally:
        cmdline = sess.public_cmdline()
        handshake = list(sess.handshake)
        sess.close()
        if recs_out:
            stem = os.path.join(out_dir, cls)
            with open(stem + ".jsonl", "w") as f:
                for rc in recs_out:
                    f.write(json.dumps(rc, separators=(",", ":")) + "\n")
            with open(stem + "_player_handshake.txt", "w") as f:
                for m in handshake:
                    f.write(m + "\n")
            rs.write_json(stem + ".meta.json", {
                "server_cmdline": cmdline, "records": len(recs_out), "cases": ncases,
                "class": cls, "seed": args.seed, "type_seed": args.type_seed,
                "complete": complete, "rig": RIG, "anchored_chains": sess.anchor, "description": CLASSES[cls][4],
                "seconds": round(time.monotonic() - t0, 1),
                "player_init": "(init TeamA (version 19)%s)" % (" (goalie)" if goalie else ""),
                "trainer_init": "(init (version 19))"})
    coverage[cls] = {"cases": ncases, "records": len(recs_out),
                     "types": len(ctx.types_seen), "retries": retries,
                     "seconds": round(time.monotonic() - t0, 1), "tags": dict(ctx.tags)}


def print_coverage(coverage, stream):
    print("coverage (cases / records = simulated steps / player types):", file=stream)
    print("%-15s %6s %8s %6s  %s" % ("class", "cases", "steps", "types", "breakdown"), file=stream)
    tc = tr = 0
    for cls, c in coverage.items():
        tags = ", ".join("%s %d" % kv for kv in sorted(c["tags"].items()))
        print("%-15s %6d %8d %3d/18  %s" % (cls, c["cases"], c["records"], c["types"], tags),
              file=stream)
        tc += c["cases"]
        tr += c["records"]
    print("%-15s %6d %8d" % ("total", tc, tr), file=stream)


def _terminate(signum, frame):
    raise SystemExit("capture_random: stopped by signal %d" % signum)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", help="output directory (one trace per class)")
    ap.add_argument("--seed", type=int, default=1, help="scenario seed (default 1)")
    ap.add_argument("--cases", type=int, default=50, help="cases per class (default 50)")
    ap.add_argument("--only", default="", help="comma-separated classes (default: all)")
    ap.add_argument("--server", help="rcssserver binary (else $RCSSSERVER, else PATH)")
    ap.add_argument("--port", type=int, default=17100,
                    help="server port; the trainer uses PORT+1, the online coach PORT+2")
    ap.add_argument("--type-seed", type=int, default=42,
                    help="player::random_seed: which 18 heterogeneous types (default 42, as "
                         "the fixtures)")
    ap.add_argument("--max-records", type=int, default=0,
                    help="cut each class at a case boundary to at most this many records")
    ap.add_argument("--natural-chains", action="store_true",
                    help="do not re-place ball and players at their printed state before every "
                         "chained cycle of the plain classes (kicks, tackles and post cycles "
                         "are re-placed anyway)")
    ap.add_argument("--list", action="store_true", help="list the classes and exit")
    args = ap.parse_args(argv)
    if args.list:
        for name, spec in CLASSES.items():
            print("%-15s [%s%s%s] %s" % (name, spec[1], ", goalie" if spec[2] else "",
                                         ", +TeamB 1" if spec[3] else "", spec[4]))
        return 0
    if not args.out:
        ap.error("--out is required")
    only = [c for c in args.only.split(",") if c] or list(CLASSES)
    bad = [c for c in only if c not in CLASSES]
    if bad:
        ap.error("unknown class(es) %s; known: %s" % (",".join(bad), ",".join(CLASSES)))
    try:
        binary = rs.find_server(args.server)
    except rs.RigError as e:
        print("capture_random: %s" % e, file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    signal.signal(signal.SIGINT, signal.default_int_handler)  # even if started with it ignored
    signal.signal(signal.SIGTERM, _terminate)
    signal.signal(signal.SIGHUP, _terminate)
    coverage = collections.OrderedDict()
    status = 0
    try:
        for cls in only:
            rs.log("capture_random: %s (seed %d, %d cases)" % (cls, args.seed, args.cases))
            run_class(cls, args, binary, args.out, coverage)
    except KeyboardInterrupt:
        print("capture_random: interrupted; the server is stopped", file=sys.stderr)
        status = 130
    except rs.RigError as e:
        print("capture_random: %s" % e, file=sys.stderr)
        status = 1
    finally:
        if coverage:
            # classes captured earlier into the same directory with the same seed stay listed
            path = os.path.join(args.out, "coverage.json")
            merged = collections.OrderedDict()
            try:
                with open(path) as f:
                    old = json.load(f)
                if old.get("seed") == args.seed:
                    merged.update((k, v) for k, v in old["classes"].items() if k in CLASSES)
            except (OSError, ValueError, KeyError):
                pass
            merged.update(coverage)
            ordered = collections.OrderedDict((k, merged[k]) for k in CLASSES if k in merged)
            rs.write_json(path, {"seed": args.seed, "classes": ordered})
            print_coverage(ordered, sys.stdout)
    return status


if __name__ == "__main__":
    sys.exit(main())
