#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# The hostile pass (the second one), as a new user would try the tool: each case is a shell command run in a fresh copy
# of a folder of valid inputs, with the exit code it must end with, a one-line message for exit 2, no hidden temporary
# file left, and a check of what is left where it matters. Not part of CI (it takes minutes and runs the tool ~500
# times); run it by hand on a release build:
#   python3 tests/cli/hostile_pass.py build/release/cli/mrs [CATEGORY]
# It prints the case counts per category and every wrong outcome. Run as root, a read-only folder is writable, so
# the read-only cases use /proc/sys instead.
import concurrent.futures as cf
import os, shutil, subprocess, sys, tempfile, time, json

M = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else os.path.abspath("build/release/cli/mrs")
WORK = tempfile.mkdtemp(prefix="mrs-hostile-")
BASE = os.path.join(WORK, "inputs")
os.makedirs(BASE)
for prepare in ["generate chair --modules 12 -o chair.json", "generate table --modules 12 -o table.json",
                "generate polycube-tree --modules 12 --seed 2 -o tree.json",
                "plan chair.json table.json --place overlap -o plan.json"]:
    subprocess.run([M] + prepare.split(), cwd=BASE, check=True, stdout=subprocess.DEVNULL)
with open(os.path.join(BASE, "readings.csv"), "w") as f:
    f.write("temperature,humidity,salinity\n20,33,34.5\n25,40,34.9\n")
with open(os.path.join(BASE, "camp.json"), "w") as f:
    f.write('{"format": "mrs-campaign-1", "name": "h", "kind": "decide", "grid": {"seed": [1, 2], "periods": [1]}}')
subprocess.run([M, "sweep", "camp.json", "--jobs", "1", "--quiet", "-o", "results.jsonl"], cwd=BASE, check=True)
with open(os.path.join(BASE, "answer.json"), "w") as f:
    subprocess.run([M, "embed", "tree.json", "chair.json", "--json"], cwd=BASE, stdout=f)
cases = []


def case(cat, name, cmd, codes=(2,), one_line=True, check=None, timeout=40, must=None):
    cases.append(dict(cat=cat, name=name, cmd=cmd, codes=codes, one_line=one_line, check=check, timeout=timeout, must=must))


def no_tmp(d):
    bad = [f for f in os.listdir(d) if ".tmp-" in f]
    return "temporaries left: %s" % bad if bad else None


READERS = {  # command with {} for the hostile input
    "show": "show {}", "render": "render {} -o out.svg", "render --plan": "render chair.json --plan {} -o out.svg",
    "embed sub": "embed {} chair.json", "embed super": "embed tree.json {}", "embed --verify": "embed tree.json chair.json --verify {}",
    "plan from": "plan {} table.json", "plan to": "plan chair.json {}", "cluster": "cluster {}",
    "cluster --plan": "cluster chair.json --plan {}", "decide": "decide {}", "decide --config": "decide readings.csv --config {}",
    "mission --readings": "mission sensing --readings {}", "sweep": "sweep {} -o r2.jsonl", "sweep --report": "sweep --report {} -o rep",
    "view": "view {} -o out.html", "view --plan": "view chair.json --plan {} -o out.html", "convert": "convert {} --to cubeslider -o out.json",
}
WRITERS = {
    "generate -o": "generate chair --modules 12 -o {}", "render -o": "render chair.json -o {}",
    "plan -o": "plan chair.json table.json --place overlap -o {}", "sweep -o": "sweep camp.json --jobs 1 -o {}",
    "view -o": "view chair.json -o {}", "convert -o": "convert chair.json --to cubeslider -o {}",
}
DIRWRITERS = {"sweep --report -o": "sweep --report results.jsonl -o {}", "demo -o": "demo --quick --only fewer -o {}",
              "scenario roombots -o": "scenario roombots --modules 10 -o {}"}

# --- Hangs: FIFOs without the other side --------------------------------------------------------------------------
for n, c in READERS.items():
    case("hangs", "reader FIFO " + n, "mkfifo ff; " + M + " " + c.format("ff"), timeout=30)
for n, c in WRITERS.items():
    case("hangs", "writer FIFO " + n, "mkfifo ff; " + M + " " + c.format("ff"), timeout=30)

# --- Crashes and blow-ups: malformed inputs to every reader --------------------------------------------------------
BAD = {
    "empty": "", "not json": "hello", "number": "5", "array": "[]", "null": "null", "truncated": '{"format": "mrs-design-1", "modules": [',
    "nul byte": '{"a": 1}\\0', "two BOMs": "\\xef\\xbb\\xbf\\xef\\xbb\\xbf{}", "huge number": '{"format": 1e999999}',
    "deep nesting": "[" * 100000, "duplicate keys": '{"format": "x", "format": "y"}', "binary": "\\x7fELF\\x01\\x02",
    "wrong format": '{"format": "mrs-design-2", "modules": []}', "bad utf8": '{"name": "\\xff\\xfe"}',
    "csv garbage": "a,b\\n1\\n", "csv nan": "temperature\\nnan\\n", "csv huge": "temperature\\n1e999\\n",
}
for rn, rc in READERS.items():
    for bn, content in BAD.items():
        # An empty results file is a sweep that ran no job (every grid point filtered out): its report says so.
        ok = (0,) if (rn, bn) == ("sweep --report", "empty") else (2,)
        case("malformed", "%s: %s" % (rn, bn), "printf '%s' > bad; %s %s" % (content.replace("'", "'\\''"), M, rc.format("bad")),
             codes=ok, one_line=ok == (2,))
    case("malformed", rn + ": directory", "mkdir dd; " + M + " " + rc.format("dd"))
    case("malformed", rn + ": missing", M + " " + rc.format("missing.json"))
    case("malformed", rn + ": /dev/zero", M + " " + rc.format("/dev/zero"))
    case("malformed", rn + ": unreadable", "printf '{}' > u; chmod 000 u; " + M + " " + rc.format("u"), codes=(2,) if os.geteuid() else (2,))

# results-line types for --report
for field, value in [("status", "5"), ("status", "null"), ("measured", '{"seconds": "x"}'), ("id", "7"), ("params", "[]"),
                     ("kind", "1"), ("counters", '"a"'), ("answer", '{"x": [1]}')]:
    line = '{"id": "a", "kind": "decide", "params": {}, "status": "ok", "measured": {"seconds": 1}}'
    j = json.loads(line)
    j[field] = json.loads(value)
    case("crash", "report %s=%s" % (field, value), "printf '%%s\\n' '%s' > rr.jsonl; %s sweep --report rr.jsonl -o rep; r=$?; [ $r = 0 ] && [ ! -f rep/report.md ] && exit 9; [ $r = 2 ] && [ -e rep ] && exit 9; exit $r" % (json.dumps(j), M),
         codes=(0, 2), one_line=False)

# --- Outputs of every kind -----------------------------------------------------------------------------------------
for wn, wc in list(WRITERS.items()) + list(DIRWRITERS.items()):
    dirw = wn in DIRWRITERS
    case("outputs", wn + " dangling link", "ln -s nowhere/x dl; " + M + " " + wc.format("dl") + "; r=$?; test -L dl && exit $r || exit 9")
    case("outputs", wn + " link loop", "ln -s la lb; ln -s lb la; " + M + " " + wc.format("la") + "; r=$?; test -L la && exit $r || exit 9")
    case("outputs", wn + " directory" if not dirw else wn + " file", ("mkdir od; " + M + " " + wc.format("od")) if not dirw else
         ("printf x > of; " + M + " " + wc.format("of") + "; r=$?; test \"$(cat of)\" = x && exit $r || exit 9"))
    case("outputs", wn + " read-only fs", M + " " + wc.format("/proc/sys/mrs-x"))
    case("outputs", wn + " empty name", M + " " + wc.format("''"))
    case("outputs", wn + " /proc", M + " " + wc.format("/proc/mrs-x"))
    if dirw:
        case("outputs", wn + " full disk", "(ulimit -f 1; " + M + " " + wc.format("fo") + "); r=$?; ls -a | grep -q tmp- && exit 9; [ $r = 2 ] && [ -e fo ] && exit 9; exit $r", codes=(0, 2), one_line=False, timeout=120)
    if not dirw:
        case("outputs", wn + " /dev/full", M + " " + wc.format("/dev/full"))
        case("outputs", wn + " /dev/null", M + " " + wc.format("/dev/null"), codes=(0,), one_line=False)
        case("outputs", wn + " full disk", "(ulimit -f 1; " + M + " " + wc.format("big.out") + "); r=$?; ls -a | grep -q tmp- && exit 9; exit $r",
             codes=(0, 2), one_line=False)
    if wn.startswith("generate") or wn.startswith("scenario"): continue
    case("outputs", wn + " onto an input", "cp chair.json in.json; " + M + " " + wc.replace("chair.json", "in.json").format("in.json") +
         "; r=$?; cmp -s in.json chair.json && exit $r || exit 9", codes=(0, 2) if dirw else (2,), one_line=not dirw)

# stdout lost
for c in ["show chair.json", "show chair.json --json", "embed tree.json chair.json", "plan chair.json table.json --place overlap",
          "decide readings.csv", "cluster chair.json", "scenario sensing --periods 2", "scenario roombots --modules 10",
          "scenario mtran --modules 10", "mission roombots --modules 10", "--help", "--version", "show --help", "generate chair --modules 12 -o -"]:
    case("stdout", c + " > /dev/full", M + " " + c + " > /dev/full")
    case("stdout", c + " | closed pipe", "set -o pipefail; " + M + " " + c + " | true; exit ${PIPESTATUS[0]}", codes=(0, 2, 141), one_line=False)

# --- Two writers, resume ---------------------------------------------------------------------------------------------
SLOW = '{"format": "mrs-campaign-1", "name": "s", "kind": "decide", "grid": {"seed": {"from": 1, "to": 40}, "periods": [300]}}'
for k in range(3):
    case("writers", "two sweeps fresh #%d" % k, "printf '%%s' '%s' > slow.json; %s sweep slow.json --jobs 1 -o w.jsonl --quiet & p=$!; sleep 0.3; %s sweep slow.json --jobs 1 -o w.jsonl; r=$?; wait $p; n=$(wc -l < w.jsonl); u=$(grep -o '^{.id.:.[^,]*,[^,]*' w.jsonl | sort -u | wc -l); test $n = $u || exit 9; exit $r" % (SLOW, M, M), timeout=120)
    case("writers", "two sweeps resume #%d" % k, "printf '%%s' '%s' > slow.json; %s sweep camp.json --jobs 1 -o w.jsonl --quiet; %s sweep slow.json --jobs 1 --resume -o w.jsonl --quiet & p=$!; sleep 0.3; %s sweep slow.json --jobs 1 --resume -o w.jsonl; r=$?; wait $p; n=$(wc -l < w.jsonl); u=$(grep -o '^{.id.:.[^,]*,[^,]*' w.jsonl | sort -u | wc -l); test $n = $u || exit 9; exit $r" % (SLOW, M, M, M), timeout=120)
case("writers", "refused resume keeps last line", "cp results.jsonl rz.jsonl; printf '{\"id\": \"x\"' >> rz.jsonl; cp rz.jsonl before; " + M +
     " sweep camp.json --resume -o rz.jsonl; r=$?; cmp -s rz.jsonl before || [ $r = 0 ] || exit 9; exit $r", codes=(0, 2), one_line=False)

# --- Signals during writes -------------------------------------------------------------------------------------------
# `set -m`: without job control bash starts background commands with SIGINT ignored, so the SIGINT cases tested nothing.
for sig in ["INT", "TERM", "HUP"]:
    case("signals", "render 1000 frames SIG" + sig, "set -m; " + M + " generate chair --modules 2000 -o c.json && " + M + " generate table --modules 2000 -o t.json && " + M +
         " plan c.json t.json --place overlap -o p.json > /dev/null; " + M + " render c.json --plan p.json --max-frames 500 -o o.svg & pid=$!; sleep 1.5; kill -" + sig +
         " $pid; wait $pid; ls -a | grep -q tmp- && exit 9; exit 2", timeout=120, one_line=False)
    case("signals", "report SIG" + sig, "set -m; " + M + " sweep --report results.jsonl -o rep & pid=$!; sleep 0.05; kill -" + sig +
         " $pid; wait $pid; ls -a | grep -q tmp && exit 9; exit 2", one_line=False)

# --- Smaller items -----------------------------------------------------------------------------------------------
D2 = '{"format": "mrs-design-1", "name": "p", "modules": [{"id": %s, "cell": [0, 0, 0]}, {"id": 1, "cell": [1, 0, 0]}]}'
case("smaller", "id -0", "printf '%s' '" + D2 % "-0" + "' > d.json; " + M + " show d.json", codes=(0,), one_line=False)
case("smaller", "id -0.0", "printf '%s' '" + D2 % "-0.0" + "' > d.json; " + M + " show d.json", codes=(0,), one_line=False)
case("smaller", "id -1", "printf '%s' '" + D2 % "-1" + "' > d.json; " + M + " show d.json")
case("smaller", "id 0.5", "printf '%s' '" + D2 % "0.5" + "' > d.json; " + M + " show d.json")
case("smaller", "id 1e400", "printf '%s' '" + D2 % "1e400" + "' > d.json; " + M + " show d.json")
case("smaller", "long real flag", M + " embed tree.json chair.json --time-limit 0." + "0" * 80 + "1", codes=(0, 1, 3), one_line=False)
case("smaller", "long real flag junk", M + " embed tree.json chair.json --time-limit 1" + "0" * 80 + "x")
case("smaller", "decide - --config -", M + " decide - --config - < readings.csv", must="standard input can be read only once")
case("smaller", "render - --plan -", M + " render - --plan - -o x.svg < chair.json", must="standard input can be read only once")
case("smaller", "plan - -", M + " plan - - < chair.json", must="standard input can be read only once")
case("smaller", "embed - -", M + " embed - - < chair.json", must="standard input can be read only once")
case("smaller", "plan -o ''", M + " plan chair.json table.json --place overlap -o ''")
case("smaller", "flag value nan", M + " embed tree.json chair.json --time-limit nan")
case("smaller", "flag value -1", M + " generate chair --modules -1")
case("smaller", "flag value 2^64", M + " generate chair --modules 18446744073709551616")
case("smaller", "unknown flag", M + " show chair.json --bogus")
case("smaller", "unknown subcommand", M + " bogus")
case("smaller", "no subcommand", M, codes=(0, 2), one_line=False)
# a plan with a non-rotation placement, a disconnecting move, tampered counts
case("smaller", "placement not a rotation", "python3 -c \"import json;p=json.load(open('plan.json'));p['placement']['rotation']=[[1,1,0],[0,1,0],[0,0,1]];json.dump(p,open('q.json','w'))\"; " + M + " render chair.json --plan q.json -o o.svg", must="placement.rotation")
case("smaller", "plan tampered actions", "python3 -c \"import json;p=json.load(open('plan.json'));p['actions'][0][1]+=1;json.dump(p,open('q.json','w'))\"; " + M + " render chair.json --plan q.json -o o.svg")
case("smaller", "plan verified false", "python3 -c \"import json;p=json.load(open('plan.json'));p['verified']=False;json.dump(p,open('q.json','w'))\"; " + M + " cluster chair.json --plan q.json")
case("smaller", "plan for another design", M + " render table.json --plan plan.json -o o.svg")
case("smaller", "report of an empty results file", "printf '' > e.jsonl; " + M + " sweep --report e.jsonl -o rep; test -f rep/report.md", codes=(0,), one_line=False)
# far-apart plan, huge ranges
case("blowups", "plan far apart", "printf '%s' '{\"format\": \"mrs-design-1\", \"name\": \"a\", \"modules\": [{\"id\": 0, \"cell\": [0,0,0]}, {\"id\": 1, \"cell\": [1,0,0]}]}' > n.json; printf '%s' '{\"format\": \"mrs-design-1\", \"name\": \"b\", \"modules\": [{\"id\": 0, \"cell\": [1048000,0,0]}, {\"id\": 1, \"cell\": [1048001,0,0]}]}' > f.json; ulimit -v 1048576; " + M + " plan n.json f.json", timeout=30)
for rng in ['{"from": 0.5, "to": 0.5, "step": 1e-300}', '{"from": 0, "to": 1000000}', '{"from": 0, "to": 1e18}', '{"from": 1, "to": 2, "step": 1e-9}']:
    case("blowups", "campaign range " + rng, "printf '%%s' '{\"format\": \"mrs-campaign-1\", \"name\": \"r\", \"kind\": \"embed\", \"params\": {\"sub_modules\": 2, \"super_modules\": 4}, \"grid\": {\"ts\": %s}}' > rg.json; ulimit -v 1048576; %s sweep rg.json -o rr.jsonl" % (rng, M), timeout=30)
case("blowups", "campaign 1000x1000 grid", "printf '%s' '{\"format\": \"mrs-campaign-1\", \"name\": \"r\", \"kind\": \"embed\", \"params\": {\"sub_modules\": 2, \"super_modules\": 4}, \"grid\": {\"seed\": {\"from\": 1, \"to\": 1000}, \"ts\": {\"from\": 1, \"to\": 100, \"step\": 0.099}}}' > rg.json; ulimit -v 1048576; " + M + " sweep rg.json -o rr.jsonl", timeout=30)
case("blowups", "render --max-frames 100000 on 4000", M + " generate chair --modules 4000 -o c4.json; " + M + " render c4.json --plan plan.json --max-frames 100000 -o o.svg", must="--max-frames")
case("blowups", "generate 10^7 modules", "ulimit -v 2097152; " + M + " generate chair --modules 10000000 -o big.json", codes=(0, 2), timeout=60, one_line=False)


def run(c):
    d = tempfile.mkdtemp(prefix="case-", dir=WORK)
    for f in os.listdir(BASE):
        shutil.copy(os.path.join(BASE, f), d)
    t0 = time.time()
    try:
        p = subprocess.run(["bash", "-c", c["cmd"]], cwd=d, capture_output=True, timeout=c["timeout"], start_new_session=True)
        code, err = p.returncode, p.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired:
        code, err = "timeout", ""
    secs = time.time() - t0
    problems = []
    if code not in c["codes"]:
        problems.append("exit %s (expected %s)" % (code, "/".join(map(str, c["codes"]))))
    if code == 2 and c["one_line"]:
        lines = [l for l in err.splitlines() if l.strip()]
        if len(lines) != 1:
            problems.append("message of %d lines" % len(lines))
    if c["must"] and c["must"] not in err:
        problems.append("message lacks %r" % c["must"])
    if "internal failure" in err or "terminate called" in err:
        problems.append("internal failure")
    t = no_tmp(d)
    if t:
        problems.append(t)
    for root, dirs, files in os.walk(d):  # chmod back for removal
        for x in dirs:
            try: os.chmod(os.path.join(root, x), 0o755)
            except OSError: pass
    shutil.rmtree(d, ignore_errors=True)
    return c, code, err.strip().splitlines()[:1], secs, problems


only = sys.argv[2] if len(sys.argv) > 2 else None
todo = [c for c in cases if not only or c["cat"] == only]
counts = {}
fails = []
with cf.ThreadPoolExecutor(max_workers=4) as pool:
    for c, code, err, secs, problems in pool.map(run, todo):
        n, f = counts.get(c["cat"], (0, 0))
        counts[c["cat"]] = (n + 1, f + (1 if problems else 0))
        if problems:
            fails.append((c["cat"], c["name"], problems, err, round(secs, 1)))
for cat, (n, f) in counts.items():
    print("%-10s %4d cases, %3d wrong" % (cat, n, f))
print("total %d cases, %d wrong" % (sum(n for n, _ in counts.values()), len(fails)))
for x in fails:
    print("WRONG", x)
shutil.rmtree(WORK, ignore_errors=True)
sys.exit(1 if fails else 0)
