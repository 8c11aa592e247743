# SPDX-License-Identifier: MIT
"""One real rcssserver in synchronous mode, driven cycle by cycle from Python.

Used by scripts/capture_random.py (standard library only, not part of the build).

A Session starts the server binary as its own process group on 127.0.0.1 (three UDP ports:
PORT, PORT+1 for the offline trainer, PORT+2 for the online coach), connects the recorded
player TeamA 1 (protocol 19, optionally as goalie), optionally an opponent TeamB 1 that only
ever sends (done), and the trainer (eye off). Each call to Session.play() is one simulated
cycle: trainer commands (each acknowledged before the next), the player's commands, (done)
from every player, then the next (fullstate ...). The result is one trace record in the
tests/data/physics format (fixtures README, "Record format").

The server is stopped by process group (SIGINT, then SIGTERM, then SIGKILL) by close(), which
the owner calls in a finally block; a Linux parent-death signal also kills it if this process
dies without running its cleanup.
"""
import ctypes
import json
import os
import re
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

HOST = "127.0.0.1"

# Every option that removes physics noise in rcssserver 19.0.0: movement and turn noise
# (ball_rand, player_rand), kick and tackle noise (the per-team factors; the per-type kick_rand
# itself is kept so that the 18 heterogeneous types are the usual ones), wind, and the catch
# probability inside the unstretched catch box.
NOISE_FREE_OPTS = (
    "server::ball_rand=0", "server::player_rand=0", "server::team_actuator_noise=true",
    "server::kick_rand_factor_l=0", "server::kick_rand_factor_r=0",
    "server::prand_factor_l=0", "server::prand_factor_r=0",
    "server::wind_none=true", "server::wind_force=0", "server::wind_rand=0",
    "server::wind_random=false", "server::catch_probability=1",
)

# "plain": trainer without referees (no play-mode changes, no goals, no field clamp).
# "referee": the referees run (needed for a real catch and for the field clamp); offside,
# free-kick faults and back passes off, and no half time (half_time < 0 disables the clock).
PROFILES = {
    "plain": ("server::coach=true",),
    "referee": ("server::coach_w_referee=true", "server::use_offside=false",
                "server::free_kick_faults=false", "server::back_passes=false",
                "server::half_time=-1"),
}

SENSOR_HEADS = ("see", "sense_body", "fullstate", "think")


class RigError(RuntimeError):
    """The server or the protocol did something the rig cannot work with."""


class Desync(RigError):
    """The server ran a cycle without our commands (e.g. it timed out waiting for (done))."""


def find_server(explicit=None):
    """The rcssserver binary: explicit path, else $RCSSSERVER, else `rcssserver` on PATH."""
    cand = explicit or os.environ.get("RCSSSERVER") or shutil.which("rcssserver")
    if not cand:
        raise RigError("no rcssserver found: pass --server PATH, set RCSSSERVER, "
                       "or put rcssserver on PATH")
    path = shutil.which(cand) if os.sep not in cand else cand
    if not path or not os.path.isfile(path) or not os.access(path, os.X_OK):
        raise RigError("rcssserver %r is not an executable file" % cand)
    return os.path.abspath(path)


def udp_port_free(port):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        s.bind(("", port))
        return True
    except OSError:
        return False
    finally:
        s.close()


def _die_with_parent():
    """preexec_fn: the kernel sends SIGKILL to the server when this process dies."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG
    except Exception:  # not Linux: the finally blocks still stop it
        pass


# ---------------------------------------------------------------------------------------------
# messages

_TOKEN = re.compile(r'\(|\)|"[^"]*"|[^\s()"]+')


def sexp(text):
    """The first s-expression of text as nested lists of atom strings."""
    root = []
    stack = [root]
    for tok in _TOKEN.findall(text):
        if tok == "(":
            stack.append([])
        elif tok == ")":
            if len(stack) == 1:
                break
            done = stack.pop()
            stack[-1].append(done)
            if len(stack) == 1:
                break
        else:
            stack[-1].append(tok)
    return root[0] if root else []


def head(msg):
    m = re.match(r"\s*\(([^\s()]+)", msg)
    return m.group(1) if m else ""


def _is_number(atom):
    try:
        float(atom)
        return True
    except (TypeError, ValueError):
        return False


def parse_fullstate(msg):
    """(fullstate T ...) of protocol 13+ -> {time, pmode, ball, players{(side, unum): {...}}}.
    Numbers are taken exactly as printed (6 significant digits)."""
    e = sexp(msg)
    if not e or e[0] != "fullstate":
        raise RigError("not a fullstate: %r" % msg[:80])
    out = {"time": int(e[1]), "pmode": None, "ball": None, "players": {}}
    for item in e[2:]:
        if not isinstance(item, list) or not item:
            continue
        tag = item[0]
        if tag == "pmode":
            out["pmode"] = item[1]
        elif isinstance(tag, list) and tag[:1] == ["b"]:
            x, y, vx, vy = (float(v) for v in item[1:5])
            out["ball"] = {"x": x, "y": y, "vx": vx, "vy": vy}
        elif isinstance(tag, list) and tag[:1] == ["p"]:
            side, unum = tag[1], int(tag[2])
            goalie = len(tag) > 4 and tag[3] == "g"
            ptype = int(tag[4] if goalie else tag[3])
            atoms = [a for a in item[1:] if not isinstance(a, list)]
            nums = [float(a) for a in atoms if _is_number(a)]
            flags = [a for a in atoms if not _is_number(a)]
            p = {"x": nums[0], "y": nums[1], "vx": nums[2], "vy": nums[3],
                 "body": nums[4], "neck": nums[5]}
            for sub in item[1:]:
                if isinstance(sub, list) and sub[:1] == ["stamina"]:
                    st = [float(v) for v in sub[1:5]]
                    p.update(stamina=st[0], effort=st[1], recovery=st[2], capacity=st[3])
            p["type"] = ptype
            if flags:
                p["flags"] = flags
            p["_goalie"] = goalie
            out["players"][(side, unum)] = p
    if out["ball"] is None:
        raise RigError("fullstate without a ball: %r" % msg[:80])
    return out


def literal(v):
    """A number as the decimal literal sent to the server (and stored as `before`)."""
    v = float(v)
    if v == 0.0:
        return "0"
    r = repr(v)
    return r[:-2] if r.endswith(".0") else r


# ---------------------------------------------------------------------------------------------
# UDP clients

class Endpoint:
    """A UDP client of the server. The server answers from a port of its own per client; the
    first reply switches the destination to it."""

    def __init__(self, port, name):
        self.name = name
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind((HOST, 0))
        self.dest = (HOST, port)
        self.switched = False

    def send(self, text):
        self.sock.sendto(text.encode("latin-1") + b"\0", self.dest)

    def recv(self, timeout):
        r, _, _ = select.select([self.sock], [], [], max(0.0, timeout))
        if not r:
            return None
        data, src = self.sock.recvfrom(1 << 16)
        if not self.switched:
            self.dest, self.switched = src, True
        return data.rstrip(b"\0").decode("latin-1")

    def expect(self, pred, timeout, what):
        """Messages up to and including the first one for which pred is true."""
        got = []
        end = time.monotonic() + timeout
        while True:
            m = self.recv(end - time.monotonic())
            if m is None:
                raise RigError("%s: no %s within %.1f s (got %r)"
                               % (self.name, what, timeout, [g[:60] for g in got[-3:]]))
            got.append(m)
            if pred(m):
                return got

    def close(self):
        self.sock.close()


# ---------------------------------------------------------------------------------------------
# the session

class Session:
    """One server run. Attributes after start(): types (id -> player_type dict of floats),
    server_param (dict of strings), handshake (list of messages), fs (last parsed fullstate)."""

    def __init__(self, binary, port, profile, goalie=False, opponent=False, type_seed=42,
                 anchor=False, verbose=False):
        if profile not in PROFILES:
            raise ValueError(profile)
        self.binary, self.port, self.profile = binary, port, profile
        self.goalie, self.opponent = goalie, opponent
        self.verbose = verbose
        # anchor: a cycle in which the trainer sets nothing starts with trainer moves of the
        # ball and the players to exactly their printed state (see play()).
        self.anchor = anchor
        self.tmp = tempfile.mkdtemp(prefix="rc2d_capture_")
        self.opts = ["server::port=%d" % port, "server::coach_port=%d" % (port + 1),
                     "server::olcoach_port=%d" % (port + 2),
                     "server::game_logging=false", "server::text_logging=false",
                     "server::keepaway_logging=false",
                     "server::game_log_dir=%s" % self.tmp, "server::text_log_dir=%s" % self.tmp,
                     "server::keepaway_log_dir=%s" % self.tmp,
                     "server::synch_mode=true", "server::fullstate_l=true",
                     "player::random_seed=%d" % type_seed]
        self.opts += list(NOISE_FREE_OPTS) + list(PROFILES[profile])
        self.proc = None
        self.clients = []
        self.me = self.opp = self.trainer_ep = None
        self.fs = None
        self.raw_fs = None
        self.msgs = []
        self.types = {}
        self.server_param = {}
        self.handshake = []
        self.cycles = 0

    # -- process ------------------------------------------------------------------------------
    def public_cmdline(self):
        return " ".join(["rcssserver"] + [o.replace(self.tmp, "<tmp>") for o in self.opts])

    def start(self):
        for p in (self.port, self.port + 1, self.port + 2):
            if not udp_port_free(p):
                raise RigError("UDP port %d is in use (pick another --port)" % p)
        env = dict(os.environ)
        env["RCSS_CONF_DIR"] = os.path.join(self.tmp, "conf")  # fresh default config
        libdir = os.path.join(os.path.dirname(os.path.dirname(self.binary)), "lib")
        if os.path.isdir(libdir):
            env["LD_LIBRARY_PATH"] = os.pathsep.join(
                [libdir] + [d for d in env.get("LD_LIBRARY_PATH", "").split(os.pathsep) if d])
        self.log_path = os.path.join(self.tmp, "server.log")
        self._log = open(self.log_path, "w")
        self.proc = subprocess.Popen([self.binary] + self.opts, cwd=self.tmp, env=env,
                                     stdin=subprocess.DEVNULL, stdout=self._log,
                                     stderr=subprocess.STDOUT, start_new_session=True,
                                     preexec_fn=_die_with_parent)
        try:
            self._connect()
        except BaseException:
            self.close()
            raise
        return self

    def _wait_bound(self, timeout=10.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if self.proc.poll() is not None:
                raise RigError("rcssserver exited with %s at start-up; its output: %s\n%s"
                               % (self.proc.returncode, self.log_path, self.server_output()[-2000:]))
            if not any(udp_port_free(p) for p in (self.port, self.port + 1, self.port + 2)):
                return
            time.sleep(0.05)
        raise RigError("rcssserver did not open its ports within %.0f s" % timeout)

    def server_output(self):
        try:
            with open(self.log_path, errors="replace") as f:
                return f.read()
        except OSError:
            return ""

    def close(self):
        """Stops the server by its process group; safe to call more than once."""
        for ep in self.clients:
            try:
                if ep is not self.trainer_ep:
                    ep.send("(bye)")
            except OSError:
                pass
            ep.close()
        self.clients = []
        if self.proc is not None and self.proc.poll() is None:
            for sig, wait in ((signal.SIGINT, 3.0), (signal.SIGTERM, 2.0), (signal.SIGKILL, 2.0)):
                try:
                    os.killpg(self.proc.pid, sig)
                except ProcessLookupError:
                    break
                try:
                    self.proc.wait(wait)
                    break
                except subprocess.TimeoutExpired:
                    continue
        if self.proc is not None:
            try:
                self._log.close()
            except Exception:
                pass
        self.proc = None
        shutil.rmtree(self.tmp, ignore_errors=True)

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.close()

    # -- connection ---------------------------------------------------------------------------
    def _connect(self):
        self._wait_bound()
        time.sleep(0.1)
        self.me = Endpoint(self.port, "TeamA 1")
        self.clients.append(self.me)
        self.me.send("(init TeamA (version 19)%s)" % (" (goalie)" if self.goalie else ""))
        got = self.me.expect(lambda m: m.startswith("(ok synch_see"), 5.0, "handshake")
        if not got[0].startswith("(init l 1 "):
            raise RigError("player init refused: %r" % got[0][:80])
        self.handshake = [m for m in got if head(m) in ("init", "server_param", "player_param",
                                                         "player_type", "ok")]
        for m in got:
            h = head(m)
            if h == "player_type":
                d = {k[0]: k[1] for k in sexp(m)[1:] if isinstance(k, list) and len(k) > 1}
                self.types[int(d["id"])] = {k: float(v) for k, v in d.items()}
            elif h == "server_param":
                self.server_param = {k[0]: k[1] for k in sexp(m)[1:]
                                     if isinstance(k, list) and len(k) > 1}
        if len(self.types) < 18:
            raise RigError("handshake has %d player types" % len(self.types))
        if self.opponent:
            self.opp = Endpoint(self.port, "TeamB 1")
            self.clients.append(self.opp)
            self.opp.send("(init TeamB (version 19))")
            got = self.opp.expect(lambda m: m.startswith("(ok synch_see"), 5.0, "handshake")
            if not got[0].startswith("(init r 1 "):
                raise RigError("opponent init refused: %r" % got[0][:80])
        self.trainer_ep = Endpoint(self.port + 1, "trainer")
        self.clients.append(self.trainer_ep)
        self.trainer_ep.send("(init (version 19))")
        self.trainer_ep.expect(lambda m: m.startswith("(init ok"), 5.0, "trainer init")
        while self.trainer_ep.recv(0.2) is not None:
            pass
        # Leave before_kick_off (players do not move there), then settle into lock step: a
        # cycle the server ran before all clients were there may still be queued.
        self._sync(first=True)
        self.trainer("(change_mode play_on)")
        for _ in range(3):
            self._sync()
        if self.fs["pmode"] != "play_on":
            raise RigError("server not in play_on after set-up: %s" % self.fs["pmode"])

    def _sync(self, first=False):
        """Sends (done) for everybody and waits until the server is idle again, taking the
        newest fullstate (used only outside recorded cycles)."""
        if not first:
            for ep in self._players():
                ep.send("(done)")
        deadline = time.monotonic() + 5.0
        for ep in self._players():
            ep_fs = self._read_until_think(ep, deadline)
            if ep is self.me:
                self._take_fs(*ep_fs)
        # drain anything that came later (a second queued think)
        for _ in range(3):
            extra = False
            for ep in self._players():
                m = ep.recv(0.15)
                while m is not None:
                    extra = True
                    if ep is self.me and head(m) == "fullstate":
                        self._take_fs(m, [])
                    m = ep.recv(0.05)
            if not extra:
                break

    def _players(self):
        return [self.me] + ([self.opp] if self.opp else [])

    def _read_until_think(self, ep, deadline):
        fs, msgs = None, []
        while True:
            m = ep.recv(deadline - time.monotonic())
            if m is None:
                raise RigError("%s: no (think) from the server (server alive: %s)"
                               % (ep.name, self.proc.poll() is None))
            if m == "(think)":
                return fs, msgs
            if ep is self.me:
                if head(m) == "fullstate":
                    fs = m
                elif head(m) not in SENSOR_HEADS:
                    msgs.append(m)

    def _take_fs(self, raw, msgs):
        if raw is None:
            raise RigError("no fullstate before (think)")
        self.raw_fs, self.fs, self.msgs = raw, parse_fullstate(raw), msgs

    # -- trainer ------------------------------------------------------------------------------
    def trainer(self, cmd, allow_error=False):
        self.trainer_ep.send(cmd)
        got = self.trainer_ep.expect(lambda m: head(m) in ("ok", "error", "warning"), 3.0,
                                     "reply to %s" % cmd)
        reply = got[-1]
        if not reply.startswith("(ok") and not allow_error:
            raise RigError("trainer %s -> %s" % (cmd, reply.strip()))
        return reply

    # -- cycles -------------------------------------------------------------------------------
    def idle(self, n=1, commands=()):
        """n unrecorded cycles (the player sends `commands` each cycle)."""
        for _ in range(n):
            for c in commands:
                self.me.send(c)
            self._lockstep()

    def _lockstep(self):
        t0 = self.fs["time"]
        for ep in self._players():
            ep.send("(done)")
        deadline = time.monotonic() + 5.0
        for ep in self._players():
            raw, msgs = self._read_until_think(ep, deadline)
            if ep is self.me:
                self._take_fs(raw, msgs)
        self.cycles += 1
        # The clock stands still in stoppage modes (after a goal, a catch fault, ...), so only
        # a jump, or a standing clock in play_on, means the server stepped without us.
        t1 = self.fs["time"]
        if t1 > t0 + 1 or t1 < t0 or (t1 == t0 and self.fs["pmode"] == "play_on"):
            raise Desync("cycle %d followed by %d (%s)" % (t0, t1, self.fs["pmode"]))
        return t0

    def mine(self, fs=None):
        return (fs or self.fs)["players"][("l", 1)]

    def theirs(self, fs=None):
        return (fs or self.fs)["players"].get(("r", 1))

    def set_type(self, ptype, side="l"):
        """Changes the heterogeneous type (this also recovers the player) in an unrecorded
        cycle and checks that fullstate shows it."""
        who = self.mine() if side == "l" else self.theirs()
        if who["type"] == ptype:
            return
        team = "TeamA" if side == "l" else "TeamB"
        self.trainer("(change_player_type %s 1 %d)" % (team, ptype))
        self.idle(1)
        who = self.mine() if side == "l" else self.theirs()
        if who["type"] != ptype:
            raise RigError("%s 1 has type %s after change_player_type %d"
                           % (team, who["type"], ptype))

    @staticmethod
    def _snap_player(p, extra=None):
        keys = ("x", "y", "vx", "vy", "body", "neck", "stamina", "effort", "recovery",
                "capacity", "type")
        d = {k: p[k] for k in keys}
        if p.get("flags"):
            d["flags"] = list(p["flags"])
        if extra:
            d.update(extra)
        return d

    def snapshot(self, fs=None):
        fs = fs or self.fs
        snap = {"ball": dict(fs["ball"]), "player": self._snap_player(self.mine(fs))}
        if self.opp:
            snap["others"] = [self._snap_player(self.theirs(fs), {"side": "r", "unum": 1})]
        return snap

    def play(self, scenario, case, step, commands=(), ball=None, me=None, them=None,
             recover=False, pre=(), post=(), park=False, params=None):
        """One recorded cycle.
        ball = (x, y, vx, vy); me / them = (x, y, body, vx, vy): set by the trainer this cycle.
        pre: trainer commands before everything else (e.g. change_mode); post: after the moves.
        park: first move both players out of the way (every player move resolves collisions
        at once, so the old positions must not touch the new ones).
        commands: the player's commands of this cycle, in order."""
        if self.anchor and ball is None and me is None and them is None and not park:
            # The server then computes from the printed (6-digit) state, as the model does;
            # otherwise a contact decided by the last digits (objects left exactly touching
            # after a collision) or a reflection at a post can go either way.
            mine, b = self.mine(), self.fs["ball"]
            ball = (b["x"], b["y"], b["vx"], b["vy"])
            me = (mine["x"], mine["y"], mine["body"], mine["vx"], mine["vy"])
            if self.opp:
                # Every player move resolves collisions at once: park first (below).
                o = self.theirs()
                them = (o["x"], o["y"], o["body"], o["vx"], o["vy"])
                park = True
        t = self.fs["time"]
        before = self.snapshot()
        src = {"ball": "fullstate", "player_kinematics": "fullstate",
               "player_stamina": "fullstate"}
        sent = list(pre)
        if recover:
            sent.append("(recover)")
        ball_cmd = None
        if ball is not None:
            bx, by, bvx, bvy = ball
            ball_cmd = "(move (ball) %s %s 0 %s %s)" % tuple(map(literal, (bx, by, bvx, bvy)))
        if park and self.opp:
            # Ball and both players out of the way, then TeamA 1, the ball (a ball move
            # resolves no collisions) and TeamB 1: only the last move sees all three at their
            # new places, so the server resolves contacts once, as the replay does.
            if ball is None:
                raise ValueError("park needs the ball's new place")
            sent.append("(move (ball) %s %s 0 0 0)" % tuple(map(literal, PARK_BALL)))
            sent.append("(move (player TeamB 1) %s)" % " ".join(map(literal, PARK_THEM)))
            sent.append("(move (player TeamA 1) %s)" % " ".join(map(literal, PARK_ME)))
            if me is not None:
                sent.append("(move (player TeamA 1) %s)" % " ".join(map(literal, me)))
            sent.append(ball_cmd)
        else:
            if ball_cmd:
                sent.append(ball_cmd)
            if me is not None:
                sent.append("(move (player TeamA 1) %s)" % " ".join(map(literal, me)))
        if them is not None:
            if not self.opp:
                raise ValueError("no opponent in this session")
            sent.append("(move (player TeamB 1) %s)" % " ".join(map(literal, them)))
        sent += list(post)
        replies = [self.trainer(c) for c in sent]

        if recover:
            for p in [before["player"]] + before.get("others", []):
                tp = self.types[p["type"]]
                p.update(stamina=float(self.server_param.get("stamina_max", 8000)),
                         recovery=1.0, effort=tp["effort_max"],
                         capacity=float(self.server_param.get("stamina_capacity", 130600)))
            src["player_stamina"] = "recover (effort=effort_max of type)"
        if park and self.opp:
            x, y, b, vx, vy = PARK_THEM
            before["others"][0].update(x=x, y=y, body=b, vx=vx, vy=vy)
            x, y, b, vx, vy = PARK_ME
            before["player"].update(x=x, y=y, body=b, vx=vx, vy=vy)
        if ball is not None:
            before["ball"] = dict(zip(("x", "y", "vx", "vy"), (float(literal(v)) for v in ball)))
            src["ball"] = "trainer_set"
        if me is not None:
            x, y, b, vx, vy = (float(literal(v)) for v in me)
            before["player"].update(x=x, y=y, body=b, vx=vx, vy=vy)
            src["player_kinematics"] = "trainer_set"
        if them is not None:
            x, y, b, vx, vy = (float(literal(v)) for v in them)
            before["others"][0].update(x=x, y=y, body=b, vx=vx, vy=vy)
        # Flags (t = tackling, k = kicked) stay as the last fullstate printed them: a move
        # does not end a tackle freeze.
        before["src"] = src

        cmds = list(commands)
        for c in cmds:
            self.me.send(c)
        self._lockstep()
        rec = {"scenario": scenario, "case": case, "step": step, "cycle": t,
               "before": before, "trainer": sent,
               "command": cmds[0] if len(cmds) == 1 else (cmds if cmds else ""),
               "after": self.snapshot(), "after_cycle": self.fs["time"],
               "pmode_after": self.fs["pmode"], "fullstate_after": self.raw_fs}
        if params:
            rec["params"] = params
        if self.msgs:
            rec["msgs"] = list(self.msgs)
        if any(not r.startswith("(ok") for r in replies):
            rec["trainer_replies"] = replies
        if self.fs["time"] != t + 1:
            rec["warning"] = "after_cycle != cycle+1"
        return rec

    def is_goalie(self):
        return self.mine()["_goalie"]


# Parking spots (x, y, body, vx, vy) far from everything the scenarios use.
PARK_ME = (-30.0, -37.0, 0.0, 0.0, 0.0)
PARK_THEM = (-26.0, -37.0, 0.0, 0.0, 0.0)
PARK_BALL = (-34.0, -37.0)


def write_json(path, obj):
    with open(path, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=False)
        f.write("\n")


def log(*a):
    print(*a, file=sys.stderr, flush=True)
