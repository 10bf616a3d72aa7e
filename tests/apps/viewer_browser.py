#!/usr/bin/env python3
"""The run viewer in a real browser (issue 19): headless Chromium driven over the DevTools
protocol on a pipe (--remote-debugging-pipe; nothing but the Python standard library).

  viewer_browser.py CHROMIUM RUN_DIR [SHOTS_DIR]

Loads RUN_DIR/viewer.html from file:// and checks, against the run's own traces read here
(signals.csv, planner.csv, scenario.yaml), that
  - the page loads with no console error and no uncaught exception;
  - played, the cursor moves (the page's time advances, the arm's wrist moves);
  - "next event" from the start reaches the first hit point at planner.csv's time;
  - at three moments the screenshot shows the arm (its colour at the midpoints of both
    links, where the traces put them), the C-space map (its grey in the map panel) and the
    cursor (its colour at the joint angles of signals.csv), checked by pixels of the PNG.
Writes the three screenshots into SHOTS_DIR when given (docs/viewer.md). Exit 0 pass,
1 fail.
"""
import base64
import fcntl
import json
import math
import os
import re
import select
import struct
import subprocess
import sys
import tempfile
import time
import zlib

ARM = (0x1F, 0x4F, 0xBF)       # COLORS.arm in viewer.js
OBSTACLE = (0x70, 0x70, 0x70)  # COLORS.obstacle / the map's grey
CURSOR = (0xE6, 0x00, 0x7E)    # COLORS.cursor
WIDTH, HEIGHT = 1280, 860


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


# ---------------------------------------------------------------- the run's own traces
def read_trace(path):
    rows, header = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            cells = line.rstrip("\n").split(",")
            if header is None:
                header = cells
            else:
                rows.append(dict(zip(header, cells)))
    return rows


def scenario_lengths(path):
    text = open(path).read()
    get = lambda key: float(re.search(r"\b" + key + r":\s*([-0-9.e]+)", text).group(1))
    return get("l1_m"), get("l2_m")


def pose_at(sig, t):
    """theta1, theta2 at t (s), linear between the recorder's rows (as the page draws)."""
    ts = [int(r["time_ns"]) * 1e-9 for r in sig]
    i = max(k for k in range(len(ts)) if ts[k] <= t) if t >= ts[0] else 0
    a = (float(sig[i]["theta1_rad"]), float(sig[i]["theta2_rad"]))
    if i + 1 >= len(ts):
        return a
    b = (float(sig[i + 1]["theta1_rad"]), float(sig[i + 1]["theta2_rad"]))
    f = (t - ts[i]) / (ts[i + 1] - ts[i])
    return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))


# ---------------------------------------------------------------- PNG (RGB/RGBA, 8 bit)
def decode_png(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("screenshot is not a PNG")
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            if depth != 8 or ctype not in (2, 6):
                fail("unexpected PNG format depth=%d colour type=%d" % (depth, ctype))
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    out = bytearray(h * stride)
    prior = bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if ft == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 0xFF
        elif ft == 2:
            line = bytearray((a + b) & 0xFF for a, b in zip(line, prior))
        elif ft == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prior[i]) >> 1)) & 0xFF
        elif ft == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prior[i]
                c = prior[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 0xFF
        out[y * stride:(y + 1) * stride] = line
        prior = line
    return w, h, bpp, out


class Image:
    def __init__(self, png):
        self.w, self.h, self.bpp, self.px = decode_png(png)

    def rgb(self, x, y):
        o = (int(y) * self.w + int(x)) * self.bpp
        return tuple(self.px[o:o + 3])

    def count(self, colour, rect, tol=6):
        x0, y0, w, h = (int(v) for v in rect)
        n = 0
        for y in range(max(0, y0), min(self.h, y0 + h)):
            for x in range(max(0, x0), min(self.w, x0 + w)):
                if all(abs(a - b) <= tol for a, b in zip(self.rgb(x, y), colour)):
                    n += 1
        return n

    def near(self, colour, x, y, r=2, tol=6):
        return self.count(colour, (x - r, y - r, 2 * r + 1, 2 * r + 1), tol) > 0


# ---------------------------------------------------------------- DevTools over a pipe
class Browser:
    def __init__(self, chromium, profile):
        to_chrome_r, self.to_chrome = os.pipe()
        self.from_chrome, from_chrome_w = os.pipe()

        def fds():  # the protocol's pipe: Chromium reads fd 3, writes fd 4
            # Out of the way first (a pipe end may itself be fd 3 or 4), then into place,
            # inheritable (dup2 onto the same number would leave close-on-exec set).
            high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (to_chrome_r, from_chrome_w)]
            for want, fd in zip((3, 4), high):
                os.dup2(fd, want)
                os.set_inheritable(want, True)

        self.proc = subprocess.Popen(
            [chromium, "--headless", "--disable-gpu", "--no-sandbox", "--no-first-run",
             "--no-default-browser-check", "--disable-extensions", "--hide-scrollbars",
             "--disable-background-networking", "--user-data-dir=" + profile,
             "--remote-debugging-pipe", "--window-size=%d,%d" % (WIDTH, HEIGHT), "about:blank"],
            preexec_fn=fds, close_fds=False, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL, env=dict(os.environ, DBUS_SESSION_BUS_ADDRESS="disabled:"))
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self.buf, self.next_id, self.events, self.session = b"", 0, [], None

    def _read_message(self, deadline):
        while b"\0" not in self.buf:
            left = deadline - time.time()
            if left <= 0:
                fail("no answer from Chromium in time")
            ready, _, _ = select.select([self.from_chrome], [], [], left)
            if ready:
                chunk = os.read(self.from_chrome, 1 << 20)
                if not chunk:
                    fail("Chromium closed the DevTools pipe (exit %s)" % self.proc.poll())
                self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def call(self, method, params=None, session=True, timeout=60):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        os.write(self.to_chrome, json.dumps(msg).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            m = self._read_message(deadline)
            if m.get("id") == self.next_id:
                if "error" in m:
                    fail("%s: %s" % (method, m["error"]))
                return m.get("result", {})
            if "method" in m:
                self.events.append(m)

    def evaluate(self, expr):
        r = self.call("Runtime.evaluate", {"expression": expr, "returnByValue": True,
                                           "awaitPromise": True})
        if "exceptionDetails" in r:
            fail("evaluating %s: %s" % (expr, json.dumps(r["exceptionDetails"])[:400]))
        return r["result"].get("value")

    def screenshot(self):
        return base64.b64decode(self.call("Page.captureScreenshot", {"format": "png"})["data"])

    def errors(self):
        out = []
        for e in self.events:
            m, p = e["method"], e.get("params", {})
            if m == "Runtime.exceptionThrown":
                out.append("uncaught: " + json.dumps(p.get("exceptionDetails", {}))[:300])
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console.%s: %s" % (p["type"], json.dumps(p.get("args"))[:300]))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                out.append("log: " + p["entry"].get("text", "")[:300])
        return out

    def close(self):
        try:
            self.call("Browser.close", session=False, timeout=10)
        except SystemExit:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    chromium, run_dir = sys.argv[1], sys.argv[2]
    shots = sys.argv[3] if len(sys.argv) > 3 else None
    page = os.path.abspath(os.path.join(run_dir, "viewer.html"))
    sig = read_trace(os.path.join(run_dir, "signals.csv"))
    plan = read_trace(os.path.join(run_dir, "planner.csv"))
    l1, l2 = scenario_lengths(os.path.join(run_dir, "scenario.yaml"))
    hits = [int(r["time_ns"]) * 1e-9 for r in plan if r["hit"] == "1"]
    leaves = [int(r["time_ns"]) * 1e-9 for r in plan if r["leave"] == "1"]
    if not hits or not leaves:
        fail("the run has no hit and leave point to look at")
    t0 = time.time()
    with tempfile.TemporaryDirectory() as profile:
        b = Browser(chromium, profile)
        target = b.call("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        b.session = b.call("Target.attachToTarget", {"targetId": target, "flatten": True},
                           session=False)["sessionId"]
        for m in ("Runtime.enable", "Log.enable", "Page.enable"):
            b.call(m)
        b.call("Emulation.setDeviceMetricsOverride",
               {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False})
        b.call("Page.navigate", {"url": "file://" + page})
        deadline = time.time() + 60
        while not b.evaluate("!!(window.skinsimViewer && window.skinsimViewer.ready)"):
            if time.time() > deadline or b.errors():
                fail("the page did not become ready: %s; status %s" %
                     (b.errors(), b.evaluate("document.getElementById('status').textContent")))
            time.sleep(0.1)
        loaded = time.time() - t0
        status = b.evaluate("document.getElementById('status').textContent")
        if not status.startswith("ok"):
            fail("status after load: " + status)
        st = b.evaluate("window.skinsimViewer.state()")
        if st["rows"] != len(sig):
            fail("the page holds %d signal rows, signals.csv %d" % (st["rows"], len(sig)))

        # Played, the cursor moves: time advances and so does the wrist.
        b.evaluate("window.skinsimViewer.seek(%r)" % hits[0])
        before = b.evaluate("window.skinsimViewer.state()")
        b.evaluate("window.skinsimViewer.play(2)")
        time.sleep(1.0)
        b.evaluate("window.skinsimViewer.pause()")
        after = b.evaluate("window.skinsimViewer.state()")
        moved = math.dist(before["wrist"], after["wrist"])
        if not (after["t"] > before["t"] + 0.2 and after["frames"] > before["frames"] + 2):
            fail("playing did not move the cursor: %s -> %s" % (before, after))
        if moved < 1e-3:
            fail("playing moved the time but not the arm (%.4f m)" % moved)
        print("played: t %.3f -> %.3f s in 1 s of wall time at 2x, %d frames, wrist moved %.3f m, "
              "frame draw median %.2f ms, max %.2f ms" % (before["t"], after["t"],
              after["frames"] - before["frames"], moved, after["frame_ms_median"],
              after["frame_ms_max"]))

        # Next event from the start walks to the first hit point.
        b.evaluate("window.skinsimViewer.seek(0)")
        t, steps = 0.0, 0
        while t is not None and t < hits[0] - 1e-9 and steps < 1000:
            t = b.evaluate("window.skinsimViewer.nextEvent()")
            steps += 1
        if t is None or abs(t - hits[0]) > 1e-9:
            fail("next event reached %s, planner.csv's first hit is at %.9f s" % (t, hits[0]))
        print("next event: %d steps to the first hit at %.6f s" % (steps, t))

        rects = b.evaluate("""(() => { const r = (id) => { const b = document.getElementById(id)
            .getBoundingClientRect(); return [b.left, b.top, b.width, b.height]; };
            return { ws: r('ws'), cs: r('cs') }; })()""")
        moments = [("hit", hits[0] + 0.5), ("following", (hits[0] + leaves[0]) / 2),
                   ("second leg", (leaves[0] + float(sig[-1]["time_ns"]) * 1e-9) / 2 + 3)]
        for k, (name, t) in enumerate(moments):
            b.evaluate("window.skinsimViewer.seek(%r)" % t)
            geo = b.evaluate("window.skinsimViewer.geometry()")
            png = b.screenshot()
            if shots:
                with open(os.path.join(shots, "viewer-%d.png" % (k + 1)), "wb") as f:
                    f.write(png)
            img = Image(png)
            th1, th2 = pose_at(sig, t)
            # The arm: its colour at the middle of each link, placed by the traces' angles.
            elbow = (l1 * math.cos(th1), l1 * math.sin(th1))
            wrist = (elbow[0] + l2 * math.cos(th1 + th2), elbow[1] + l2 * math.sin(th1 + th2))
            ws = rects["ws"]
            to_px = lambda p: (ws[0] + geo["ws"]["x0"] + p[0] * geo["ws"]["scale"],
                               ws[1] + geo["ws"]["y0"] - p[1] * geo["ws"]["scale"])
            for label, p in (("upper arm", (elbow[0] / 2, elbow[1] / 2)),
                             ("forearm", ((elbow[0] + wrist[0]) / 2, (elbow[1] + wrist[1]) / 2))):
                x, y = to_px(p)
                if not img.near(ARM, x, y, 3):
                    fail("%s: no arm colour at the %s's middle (%.0f, %.0f): %s" %
                         (name, label, x, y, img.rgb(x, y)))
            arm_px = img.count(ARM, ws)
            # The map: obstacle grey in the C-space panel; the cursor at the traces' angles.
            cs = rects["cs"]
            map_px = img.count(OBSTACLE, cs, tol=2)
            cx = cs[0] + geo["cs"]["x0"] + math.degrees(th1) * geo["cs"]["px_per_deg"]
            cy = cs[1] + geo["cs"]["y0"] - math.degrees(th2) * geo["cs"]["px_per_deg"]
            if not img.near(CURSOR, cx, cy, 3):
                fail("%s: no cursor colour at (%.0f, %.0f) for theta (%.2f, %.2f) deg: %s" %
                     (name, cx, cy, math.degrees(th1), math.degrees(th2), img.rgb(cx, cy)))
            if arm_px < 500 or map_px < 2000:
                fail("%s: too few arm (%d) or map (%d) pixels" % (name, arm_px, map_px))
            print("%s at %.3f s: arm %d px, map %d px, cursor at (%.0f, %.0f), screenshot %d KB" %
                  (name, t, arm_px, map_px, cx, cy, len(png) // 1024))
        errors = b.errors()
        b.close()
    if errors:
        fail("console errors: %s" % errors)
    print("viewer in Chromium: all checks passed (page ready in %.1f s, %.1f s in all)" %
          (loaded, time.time() - t0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
