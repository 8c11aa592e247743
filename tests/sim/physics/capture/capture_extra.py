#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Records extra noise-free physics traces from a real rcssserver 19.0.0, in the record format
of tests/data/physics (fixtures README, "physics/"), for what the bundled traces do not cover:
goal posts, bipedal dashes and the players' field clamp (which needs the referees).

Usage: capture_extra.py SERVER_BINARY OUT_DIR [BASE_PORT]
Writes OUT_DIR/extra.jsonl (+ extra.meta.json, extra_player_handshake.txt),
OUT_DIR/extra_referee.jsonl and OUT_DIR/extra_two_players.jsonl (+ meta, handshake; the
records of the last one have an extra "others" list with the second player, TeamB 1). Loopback only; the server is killed after.
"""
import json, os, re, socket, subprocess, sys, tempfile, time

NOISE_FREE = ("server::ball_rand=0 server::player_rand=0 server::team_actuator_noise=true "
              "server::kick_rand_factor_l=0 server::kick_rand_factor_r=0 server::prand_factor_l=0 "
              "server::prand_factor_r=0 server::wind_none=true server::wind_force=0 server::wind_rand=0 "
              "server::wind_random=false server::catch_probability=1").split()


class Client:
    def __init__(self, port, init):
        self.s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.s.bind(("127.0.0.1", 0))
        self.s.settimeout(5.0)
        self.addr = ("127.0.0.1", port)
        self.send(init)

    def send(self, msg):
        self.s.sendto(msg.encode() + b"\0", self.addr)

    def recv(self):
        data, addr = self.s.recvfrom(65536)
        self.addr = addr  # the server answers from the client's dedicated port
        return data.rstrip(b"\0").decode(errors="replace")


NUM = r"(-?[0-9.eE+-]+)"
BALL_RE = re.compile(r"\(\(b\) " + " ".join([NUM] * 4) + r"\)")
PLAYER_RE = re.compile(r"\(\(p ([lr]) (\d+) (g )?(\d+)\) " + " ".join([NUM] * 6) +
                       r" \(focus_point [^)]*\) \(stamina " + " ".join([NUM] * 4) + r"\)([^)]*)\)")


def parse_player(m):
    vals = [float(x) for x in m.groups()[4:14]]
    player = dict(zip("x y vx vy body neck stamina effort recovery capacity".split(), vals))
    player["type"] = int(m.group(4))
    flags = m.group(15).split()
    if flags:
        player["flags"] = flags
    return player


def parse_fullstate(fs):
    b = BALL_RE.search(fs)
    pm = re.search(r"\(pmode (\w+)\)", fs).group(1)
    out = {"ball": dict(zip("x y vx vy".split(), [float(x) for x in b.groups()]))}
    others = []
    for m in PLAYER_RE.finditer(fs):
        if m.group(1) == "l" and m.group(2) == "1":
            out["player"] = parse_player(m)
        else:
            o = parse_player(m)
            o["side"] = m.group(1)
            o["unum"] = int(m.group(2))
            others.append(o)
    if others:
        out["others"] = others
    return out, pm


class Capture:
    def __init__(self, server, port, extra_opts, name, out_dir, opponent=False):
        self.conf = tempfile.mkdtemp(prefix="rcsscfg_")
        self.logd = tempfile.mkdtemp(prefix="rcsslog_")
        self.opts = [f"server::port={port}", f"server::coach_port={port + 1}",
                     f"server::olcoach_port={port + 2}", "server::game_logging=false",
                     "server::text_logging=false", "server::keepaway_logging=false",
                     f"server::game_log_dir={self.logd}", f"server::text_log_dir={self.logd}",
                     f"server::keepaway_log_dir={self.logd}", "server::synch_mode=true",
                     "server::fullstate_l=true", "player::random_seed=42"] + NOISE_FREE + extra_opts
        env = dict(os.environ, RCSS_CONF_DIR=self.conf)
        self.proc = subprocess.Popen([server] + self.opts, env=env, cwd=self.logd,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(1.0)
        self.name, self.out_dir = name, out_dir
        self.player = Client(port, "(init TeamA (version 19))")
        self.handshake = []
        while True:
            m = self.player.recv()
            self.handshake.append(m)
            if m.startswith("(ok synch_see)"):
                break
        self.other = None
        if opponent:
            # A second player, TeamB 1, that only ever sends (done): a body to collide with.
            self.other = Client(port, "(init TeamB (version 19))")
            while not self.other.recv().startswith("(ok synch_see)"):
                pass
        self.trainer = Client(port + 1, "(init (version 19))")
        self.trainer_wait("(init ok)")
        self.records = []
        self.last_fs = self.wait_think()
        self.trainer_cmd("(change_mode play_on)")
        self.done()
        self.last_fs = self.wait_think()

    def trainer_wait(self, head):
        while True:
            m = self.trainer.recv()
            if m.startswith(head) or m.startswith("(error"):
                return m

    def trainer_cmd(self, cmd):
        self.trainer.send(cmd)
        r = self.trainer_wait("(ok")
        if r.startswith("(error"):
            raise RuntimeError(f"{cmd}: {r}")

    def wait_think(self):
        fs = None
        while True:
            m = self.player.recv()
            if m.startswith("(fullstate"):
                fs = m
            elif m.startswith("(think)"):
                break
        # If a cycle ran before our commands arrived (start-up race), the next one is already
        # queued: drain to the newest think so `before` is the state the commands act on.
        self.player.s.settimeout(0.2)
        try:
            while True:
                m = self.player.recv()
                if m.startswith("(fullstate"):
                    fs = m
        except socket.timeout:
            pass
        self.player.s.settimeout(5.0)
        if self.other:
            while not self.other.recv().startswith("(think)"):
                pass
            self.other.s.settimeout(0.05)
            try:
                while True:
                    self.other.recv()
            except socket.timeout:
                pass
            self.other.s.settimeout(5.0)
        return fs

    def done(self):
        self.player.send("(done)")
        if self.other:
            self.other.send("(done)")

    def cycle(self, scenario, case, step, trainer, commands, before_override=None):
        before, _ = parse_fullstate(self.last_fs)
        src = {"ball": "fullstate", "player_kinematics": "fullstate", "player_stamina": "fullstate"}
        for t in trainer:
            self.trainer_cmd(t)
        if before_override:
            before["ball"].update(before_override.get("ball", {}))
            before["player"].update(before_override.get("player", {}))
            for o, ov in zip(before.get("others", []), before_override.get("others", [])):
                o.update(ov)
            src = {"ball": "trainer_set", "player_kinematics": "trainer_set",
                   "player_stamina": "recover (effort=effort_max of type)" if "(recover)" in trainer
                   else "fullstate"}
        if "(recover)" in trainer:
            for p in [before["player"]] + before.get("others", []):
                p.update({"stamina": 8000.0, "effort": 1.0, "recovery": 1.0, "capacity": 130600.0})
        before["src"] = src
        before["player"].pop("flags", None)
        for o in before.get("others", []):
            o.pop("flags", None)
        for c in commands:
            self.player.send(c)
        self.done()
        cyc = int(re.match(r"\(fullstate (\d+)", self.last_fs).group(1))
        fs = self.wait_think()
        after_cyc = int(re.match(r"\(fullstate (\d+)", fs).group(1))
        if after_cyc != cyc + 1:
            raise RuntimeError(f"out of step: commands at {cyc}, fullstate {after_cyc}")
        after, pm = parse_fullstate(fs)
        cmd = commands[0] if len(commands) == 1 else (commands if commands else "")
        self.records.append({"scenario": scenario, "case": case, "step": step, "cycle": cyc,
                             "before": before, "trainer": trainer, "command": cmd, "after": after,
                             "after_cycle": cyc + 1, "pmode_after": pm, "fullstate_after": fs})
        self.last_fs = fs

    def setup(self, scenario, case, ball, player, commands, chain=0, chain_commands=None, opponent=None):
        bx, by, bvx, bvy = ball
        px, py, body, pvx, pvy = player
        trainer = ["(recover)"]
        if opponent:
            # Park both players first: every player move resolves collisions at once, and the
            # previous case's positions must not touch the new ones.
            trainer += ["(move (player TeamB 1) -30 -30 0 0 0)", "(move (player TeamA 1) -35 -30 0 0 0)"]
        trainer += [f"(move (ball) {bx} {by} 0 {bvx} {bvy})",
                    f"(move (player TeamA 1) {px} {py} {body} {pvx} {pvy})"]
        if opponent:
            ox, oy, obody, ovx, ovy = opponent
            trainer.append(f"(move (player TeamB 1) {ox} {oy} {obody} {ovx} {ovy})")
        ov = {"ball": {"x": bx, "y": by, "vx": bvx, "vy": bvy},
              "player": {"x": px, "y": py, "vx": pvx, "vy": pvy, "body": body, "neck": 0.0}}
        if opponent:
            ov["others"] = [{"x": ox, "y": oy, "vx": ovx, "vy": ovy, "body": obody, "neck": 0.0}]
        self.cycle(scenario, case, 0, trainer, commands, ov)
        for k in range(chain):
            self.cycle(scenario, case, k + 1, [], chain_commands if chain_commands is not None else [])

    def finish(self):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        base = os.path.join(self.out_dir, self.name)
        with open(base + ".jsonl", "w") as f:
            for r in self.records:
                f.write(json.dumps(r, separators=(",", ":")) + "\n")
        with open(base + "_player_handshake.txt", "w") as f:
            for m in self.handshake:
                f.write(m + "\n")
        cmdline = "rcssserver " + " ".join(o.replace(self.logd, "<tmp>") for o in self.opts)
        with open(base + ".meta.json", "w") as f:
            json.dump({"server_cmdline": cmdline, "records": len(self.records),
                       "player_init": "(init TeamA (version 19))", "trainer_init": "(init (version 19))"},
                      f, indent=1)


def main():
    server, out_dir = sys.argv[1], sys.argv[2]
    port = int(sys.argv[3]) if len(sys.argv) > 3 else 6150
    far = (-40.0, 30.0, 0.0, 0.0, 0.0)
    c = Capture(server, port, ["server::coach=true"], "extra", out_dir)
    try:
        # Goal posts: the ball against each post, head-on, glancing, from behind, from inside.
        posts = [("head_on_r_b", (51.0, 7.07, 1.5, 0.0)), ("glancing_r_b", (51.5, 6.6, 1.2, 0.3)),
                 ("from_goal_r_b", (53.5, 7.2, -1.5, 0.0)), ("inside_post_r_b", (52.44, 7.0, 0.0, 0.0)),
                 ("head_on_l_t", (-51.0, -7.07, -1.5, 0.0)), ("oblique_l_b", (-51.0, 8.0, -1.2, -0.45)),
                 ("fast_r_t", (49.5, -7.1, 3.0, 0.0)), ("diag_r_t", (51.3, -5.9, 0.8, -0.8))]
        for name, ball in posts:
            c.setup("post", name, ball, far, [], chain=5)
        # A player running into a post.
        c.setup("post", "player_dash_into_post", (0.0, 0.0, 0.0, 0.0), (51.0, 7.07, 0.0, 0.0, 0.0),
                ["(dash 100)"], chain=5, chain_commands=["(dash 100)"])
        # Bipedal dashes from rest (body 30) and while moving.
        legs = ["(dash (l 100 0))", "(dash (r 100 0))", "(dash (l 100 0) (r 50 0))",
                "(dash (l 80 30) (r 80 -30))", "(dash (l 100 90) (r 100 -90))",
                "(dash (r 60 45) (l 20 -120))", "(dash (l 100 180) (r 100 180))",
                "(dash (l 70 12.4) (r 30 -67.6))"]
        for k, cmd in enumerate(legs):
            c.setup("bipedal", f"rest_{k}", (30.0, -30.0, 0.0, 0.0), (-20.0, 10.0, 30.0, 0.0, 0.0), [cmd])
            c.setup("bipedal", f"moving_{k}", (30.0, -30.0, 0.0, 0.0), (-20.0, 10.0, 30.0, 0.3, -0.2), [cmd],
                    chain=2, chain_commands=[cmd])
        # Kick and bipedal dash in one cycle (fact sheet Q1).
        c.setup("bipedal", "kick_plus_legs", (-19.5, 10.2, 0.0, 0.0), (-20.0, 10.0, 30.0, 0.0, 0.0),
                ["(kick 50 90)", "(dash (l 100 0) (r 100 0))"])
    finally:
        c.finish()
    r = Capture(server, port + 10, ["server::coach_w_referee=true", "server::use_offside=false",
                                    "server::free_kick_faults=false", "server::back_passes=false"],
                "extra_referee", out_dir)
    try:
        # Field clamp: players running out of the pitch + 5 m box (ball kept still in play).
        r.setup("field_clamp", "right_edge", (0.0, 0.0, 0.0, 0.0), (56.8, 0.0, 0.0, 0.9, 0.0),
                ["(dash 100)"], chain=3, chain_commands=["(dash 100)"])
        r.setup("field_clamp", "bottom_edge", (0.0, 0.0, 0.0, 0.0), (10.0, 38.7, 90.0, 0.0, 0.8),
                ["(dash 100)"], chain=3, chain_commands=["(dash 100)"])
        r.setup("field_clamp", "corner_tl", (0.0, 0.0, 0.0, 0.0), (-57.2, -38.8, -135.0, -0.5, -0.5),
                ["(dash 100)"], chain=3, chain_commands=["(dash 100)"])
    finally:
        r.finish()
    t = Capture(server, port + 20, ["server::coach=true"], "extra_two_players", out_dir, opponent=True)
    try:
        # Player-player collisions: TeamA 1 dashes into TeamB 1 standing (head-on, offset), both
        # running at each other, an overlap at placement, and a three-body case with the ball.
        t.setup("players", "dash_into_standing", (0.0, 30.0, 0.0, 0.0), (-2.0, 0.0, 0.0, 0.0, 0.0),
                ["(dash 100)"], chain=4, chain_commands=["(dash 100)"], opponent=(0.0, 0.0, 180.0, 0.0, 0.0))
        t.setup("players", "dash_into_offset", (0.0, 30.0, 0.0, 0.0), (-2.0, 0.0, 0.0, 0.0, 0.0),
                ["(dash 100)"], chain=4, chain_commands=["(dash 100)"], opponent=(0.0, 0.35, 90.0, 0.0, 0.0))
        t.setup("players", "head_on", (0.0, 30.0, 0.0, 0.0), (-1.0, 0.0, 0.0, 0.6, 0.0),
                [], chain=3, opponent=(0.5, 0.0, 180.0, -0.6, 0.0))
        t.setup("players", "overlap_at_placement", (0.0, 30.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0, 0.0),
                [], chain=2, opponent=(0.2, 0.1, 0.0, 0.0, 0.0))
        t.setup("players", "three_body", (0.3, 0.05, 0.0, 0.0), (-1.5, 0.0, 0.0, 0.0, 0.0),
                ["(dash 100)"], chain=3, chain_commands=["(dash 100)"], opponent=(0.75, 0.0, 180.0, 0.0, 0.0))
    finally:
        t.finish()


if __name__ == "__main__":
    main()
