"""Issue 19 part 5: docs/traces.md's table "Files a run writes" against a run folder, both
ways: every file listed is there (unless its row says "only ..."), every file there is
listed, each CSV's header is its row's column list, in order, and every CSV header is in
the name_unit style. Usage: traces_doc_check.py DOCS_TRACES_MD RUN_DIR"""
import gzip
import os
import re
import sys


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def table(md):
    text = open(md).read()
    start = text.index("## Files a run writes")
    rows = []
    for line in text[start:].splitlines()[1:]:
        if line.startswith("## "):
            break
        if not line.startswith("| `"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        files = re.findall(r"`([^`]+)`", cells[0])
        content = cells[2]
        columns = []
        if cells[1] == "signal":
            listed = content.split(":", 1)[1].split(" (")[0]
            columns = re.findall(r"`([^`]+)`", listed)
        rows.append((files, "(only" in content, columns))
    if not rows:
        fail("no rows in the table of " + md)
    return rows


UNIT = re.compile(r"^[a-z][a-z0-9_]*?(_(ns|s|m|rad|rad_s|deg|V|A|Hz|Nm|count))?$")


def main(md, run):
    rows = table(md)
    present = {f for f in os.listdir(run) if f != ".skinsim-output"}
    listed = {}
    for files, optional, columns in rows:
        for f in files:
            listed[f] = (optional, columns)
    for f, (optional, columns) in sorted(listed.items()):
        if f not in present and not optional:
            fail("docs/traces.md lists %s, the run did not write it" % f)
    extra = sorted(present - set(listed))
    if extra:
        fail("the run wrote files docs/traces.md does not list: %s" % extra)
    csvs = 0
    for f in sorted(present):
        if not f.endswith(".csv") and not f.endswith(".csv.gz"):
            continue
        path = os.path.join(run, f)
        with (gzip.open(path, "rt") if f.endswith(".gz") else open(path)) as fh:
            lines = [l for l in fh if not l.startswith("#")]
        header = lines[0].rstrip("\n").split(",")
        if header != listed[f][1]:
            fail("%s: header %s, docs/traces.md says %s" % (f, header, listed[f][1]))
        bad = [c for c in header if not UNIT.match(c)]
        if bad:
            fail("%s: columns not in the name_unit style: %s" % (f, bad))
        csvs += 1
    print("traces doc: %d files listed, %d present, %d CSV headers as documented"
          % (len(listed), len(present), csvs))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
