"""Issue 19 part 3: a run's digital.vcd read by a VCD parser of its own (not skinsim's),
checked against the IEEE 1364 syntax GTKWave needs and, value by value, against the CSV
traces of the same run; digital.gtkw names only variables the VCD has; digital.fst, when
vcd2fst made it, reads back through GTKWave's fst2vcd with the same changes.
Usage: waves_check.py RUN_DIR"""
import csv
import gzip
import math
import os
import shutil
import subprocess
import sys


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def parse_vcd(text):
    """{full name: (type, width, [(t, value)])}; value int for wires, float for reals."""
    tok = text.split()
    i, scopes, ids, out, now, defs = 0, [], {}, {}, None, True
    def body():
        nonlocal i
        b = []
        i += 1
        while tok[i] != "$end":
            b.append(tok[i])
            i += 1
        return b
    while i < len(tok):
        t = tok[i]
        if defs:
            if t == "$scope":
                b = body()
                if len(b) != 2 or b[0] != "module":
                    fail("bad $scope %s" % b)
                scopes.append(b[1])
            elif t == "$upscope":
                body()
                scopes.pop()
            elif t == "$var":
                b = body()
                kind, width, code, name = b[0], int(b[1]), b[2], b[3]
                if kind not in ("wire", "real"):
                    fail("var type " + kind)
                if kind == "real" and (width != 64 or len(b) != 4):
                    fail("real var %s must be '$var real 64 id name'" % name)
                if kind == "wire" and width > 1 and b[4:] != ["[%d:0]" % (width - 1)]:
                    fail("range of " + name)
                if code in ids:
                    fail("duplicate id " + code)
                full = ".".join(scopes + [name])
                ids[code] = full
                out[full] = (kind, width, [])
            elif t == "$enddefinitions":
                body()
                if scopes:
                    fail("unbalanced scopes")
                defs = False
            elif t in ("$version", "$timescale", "$comment", "$date"):
                b = body()
                if t == "$timescale" and "".join(b) != "1ns":
                    fail("timescale " + "".join(b))
            else:
                fail("unexpected %s in the header" % t)
            i += 1
            continue
        if t[0] == "#":
            tn = int(t[1:])
            if now is not None and tn <= now:
                fail("time not increasing at " + t)
            now = tn
        elif t in ("$dumpvars", "$end"):
            pass
        elif t[0] == "r":
            i += 1
            kind, _, ch = out[ids[tok[i]]]
            if kind != "real":
                fail("real value for a wire")
            add(ch, now, float(t[1:]))
        elif t[0] == "b":
            i += 1
            kind, width, ch = out[ids[tok[i]]]
            if kind != "wire" or len(t) - 1 != width:
                fail("vector %s not full width %d" % (t, width))
            add(ch, now, int(t[1:], 2))
        elif t[0] in "01":
            kind, width, ch = out[ids[t[1:]]]
            if width != 1:
                fail("scalar value of a vector")
            add(ch, now, int(t[0]))
        else:
            fail("unexpected token " + t)
        i += 1
    for name, (_, _, ch) in out.items():
        if not ch or ch[0][0] != 0:
            fail(name + " has no $dumpvars value at #0")
    return out


def add(ch, now, v):
    """A change at an instant already listed replaces it ($dumpvars, then a change at #0)."""
    if ch and ch[-1][0] == now:
        ch[-1] = (now, v)
    else:
        ch.append((now, v))


def value_at(changes, t):
    """The value after every change at or before t (the last one of an instant wins)."""
    lo, hi = 0, len(changes)
    while lo < hi:
        mid = (lo + hi) // 2
        if changes[mid][0] <= t:
            lo = mid + 1
        else:
            hi = mid
    return changes[lo - 1][1]


def open_trace(path):
    """A trace as written: the plain file (--full-traces) or its .gz (the default)."""
    if os.path.isfile(path):
        return open(path)
    return gzip.open(path + ".gz", "rt")


def rows(path):
    with open_trace(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def signed8(v):
    return v - 256 if v >= 128 else v


def main(run):
    with open_trace(os.path.join(run, "digital.vcd")) as f:
        vcd = parse_vcd(f.read())
    full = os.path.isfile(os.path.join(run, "digital.vcd"))
    modes = dict(line.split(None, 1) for line in open(os.path.join(run, "digital_mode.filter")))
    modes = {int(k): v.strip() for k, v in modes.items()}
    samples = rows(os.path.join(run, "adc_samples.csv"))
    if not samples:
        fail("no ADC samples")
    n = 0
    for r in samples:
        t, m = int(r["time_ns"]), int(r["module"])
        a = value_at(vcd["skinsim.module%d.analog_out_V" % m][2], t)
        c = value_at(vcd["skinsim.module%d.adc_code" % m][2], t)
        if a != float(r["sampled_V"]) or c != int(r["code_count"]):
            fail("t=%d module %d: VCD %r/%r, adc_samples.csv %s/%s" %
                 (t, m, a, c, r["sampled_V"], r["code_count"]))
        sel = value_at(vcd["skinsim.senscon.select_byte"][2], t)
        if sel != 0x80 | (m << 4) | int(r["pair"]):
            fail("t=%d select byte 0x%02x for module %d pair %s" % (t, sel, m, r["pair"]))
        if value_at(vcd["skinsim.senscon.mux_addr"][2], t) != int(r["pair"]):
            fail("t=%d mux_addr" % t)
        n += 1
    sig = rows(os.path.join(run, "signals.csv"))
    for r in sig:
        t = int(r["time_ns"])
        mode = modes[value_at(vcd["skinsim.planner.mode"][2], t)]
        c1 = signed8(value_at(vcd["skinsim.servo.cmd1_count"][2], t))
        c2 = signed8(value_at(vcd["skinsim.servo.cmd2_count"][2], t))
        if (mode, c1, c2) != (r["mode"], int(r["cmd1_count"]), int(r["cmd2_count"])):
            fail("t=%d: VCD %s %d %d, signals.csv %s %s %s" %
                 (t, mode, c1, c2, r["mode"], r["cmd1_count"], r["cmd2_count"]))
    # Real edges, not the recorder's grid: some command change falls between its rows.
    period = int(sig[1]["time_ns"]) - int(sig[0]["time_ns"])
    if all(t % period == 0 for t, _ in vcd["skinsim.servo.cmd1_count"][2]):
        fail("servo commands change only on the recorder's grid")
    if len({v for _, v in vcd["skinsim.planner.mode"][2]}) < 2:
        fail("the planner mode never changes")
    # The save file: balanced groups, every trace a VCD variable, its filter beside it.
    depth, names = 0, []
    for line in open(os.path.join(run, "digital.gtkw")):
        line = line.rstrip("\n")
        if line.startswith("@"):
            flags = int(line[1:], 16)
            depth += (flags >> 23) & 1
            depth -= (flags >> 24) & 1
            if depth < 0:
                fail("group end before its begin")
        elif line.startswith("^1 "):
            if not os.path.isfile(os.path.join(run, line[3:])):
                fail("filter file " + line[3:])
        elif line.startswith("skinsim."):
            names.append(line.split("[")[0])
    if depth != 0:
        fail("unbalanced groups in digital.gtkw")
    missing = [x for x in names if x not in vcd]
    if missing or set(names) != set(vcd):
        fail("digital.gtkw names %s; VCD has %s" % (sorted(names), sorted(vcd)))
    fst = os.path.join(run, "digital.fst")
    if not full and os.path.exists(fst):
        fail("digital.fst beside the compact digital.vcd.gz (written with --full-traces only)")
    if full and shutil.which("vcd2fst"):
        if not os.path.isfile(fst):
            fail("vcd2fst is on PATH but no digital.fst")
        back = subprocess.run(["fst2vcd", fst], check=True, capture_output=True, text=True).stdout
        # fst2vcd writes a $date of its own; the variables and their changes are compared.
        b = parse_fst_vcd(back)
        for name, (kind, _, ch) in vcd.items():
            if name not in b:
                fail("digital.fst lacks %s (it has %s)" % (name, sorted(b)))
            got = b[name][2]
            if [c[0] for c in got] != [c[0] for c in ch] or any(
                    (x[1] != y[1]) if kind == "wire" else not math.isclose(x[1], y[1], rel_tol=1e-15)
                    for x, y in zip(got, ch)):
                fail("digital.fst differs on " + name)
        print("waves: digital.fst reads back through fst2vcd with the same changes")
    elif os.path.exists(fst):
        fail("digital.fst without vcd2fst")
    print("waves: %d ADC samples and %d signal rows agree with digital.vcd (%d variables)"
          % (n, len(sig), len(vcd)))


def parse_fst_vcd(text):
    """fst2vcd's output: the same variables, loosely (it may reorder and merge scopes)."""
    out, ids, scopes, now = {}, {}, [], 0
    lines = text.split("\n")
    defs = True
    for line in lines:
        w = line.split()
        if not w:
            continue
        if defs:
            if w[0] == "$scope":
                scopes.append(w[2])
            elif w[0] == "$upscope":
                scopes.pop()
            elif w[0] == "$var":
                full = ".".join(scopes + [w[4]])
                ids.setdefault(w[3], []).append(full)
                out[full] = (w[1], int(w[2]), [])
            elif w[0] == "$enddefinitions":
                defs = False
            continue
        s = w[0]
        if s[0] == "#":
            now = int(s[1:])
            continue
        if s[0] in "rR":
            code, v = w[1], float(s[1:])
        elif s[0] in "bB":
            code, v = w[1], int(s[1:], 2)
        elif s[0] in "01":
            code, v = s[1:], int(s[0])
        else:
            continue
        for full in ids.get(code, []):
            ch = out[full][2]
            if ch and ch[-1][0] == now:
                ch[-1] = (now, v)
            elif not ch or ch[-1][1] != v:
                ch.append((now, v))
    return out


if __name__ == "__main__":
    main(sys.argv[1])
