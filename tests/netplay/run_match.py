#!/usr/bin/env python3
"""A netplay match on loopback for ctest (label netplay): one host and its
joiners as `traction netplay` processes, each a child of this script, ended
by pid when the deadline passes. Passes when every process exits as expected
and every peer's last line has the same state hash and no desync.

  run_match.py TRACTION --timeout S [--host "ARGS"] [--join "ARGS"]... [checks]

--join ARGS may start with "@S " to start that joiner S wall seconds after
the host listens; "{port}" in any ARGS is the host's port. Checks:
  --expect-exit ROLE:CODE   ROLE host, join1, join2, ... (default: all 0)
  --expect-seat SEAT:KIND   the host's seat line says seat SEAT is KIND at the end
  --expect-min-rollbacks N  every playing peer rolled back at least N times
  --hostile KIND:COUNT      also run the hostile peer (netplay_hostile) against the host
  --no-hash-check ROLE      ROLE's hash is not compared (a leaver's)
  --expect-text ROLE:REGEX  ROLE's output has a line matching REGEX
  --hostile-bin PATH        the hostile peer's program
A raw attacker's "hostile: sent N datagrams" must be matched by at least N
dropped in the host's count.
"""
import os
import re
import signal
import subprocess
import sys
import tempfile
import time


def main():
    args = sys.argv[1:]
    traction = args.pop(0)
    timeout = 60.0
    host_args = ""
    joins = []
    expect_exit = {}
    expect_seat = []
    min_rollbacks = 0
    hostile = []
    hostile_bin = None
    no_hash = set()
    expect_text = []
    while args:
        a = args.pop(0)
        if a == "--timeout":
            timeout = float(args.pop(0))
        elif a == "--host":
            host_args = args.pop(0)
        elif a == "--join":
            joins.append(args.pop(0))
        elif a == "--expect-exit":
            role, code = args.pop(0).split(":")
            expect_exit[role] = int(code)
        elif a == "--expect-seat":
            seat, kind = args.pop(0).split(":")
            expect_seat.append((int(seat), kind))
        elif a == "--expect-min-rollbacks":
            min_rollbacks = int(args.pop(0))
        elif a == "--hostile":
            hostile.append(args.pop(0))
        elif a == "--hostile-bin":
            hostile_bin = args.pop(0)
        elif a == "--expect-text":
            expect_text.append(args.pop(0))
        elif a == "--no-hash-check":
            no_hash.add(args.pop(0))
        else:
            print("run_match.py: unknown option " + a)
            return 2

    work = tempfile.mkdtemp(prefix="traction-netplay-")
    port_file = os.path.join(work, "port")
    deadline = time.time() + timeout
    procs = {}  # role -> (Popen, log path)

    def start(role, argv):
        log = open(os.path.join(work, role + ".log"), "w+")
        p = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, cwd=work)
        procs[role] = (p, log)

    start("host", [traction, "netplay", "host", "--port", "0", "--port-file", port_file, "--dump-dir", work] + host_args.split())
    while not os.path.exists(port_file) or not open(port_file).read().strip():
        if time.time() > deadline or procs["host"][0].poll() is not None:
            break
        time.sleep(0.01)
    port = open(port_file).read().strip() if os.path.exists(port_file) else "0"
    t0 = time.time()
    pending = []
    for i, j in enumerate(joins):
        delay = 0.0
        m = re.match(r"@([0-9.]+)\s+(.*)", j)
        if m:
            delay, j = float(m.group(1)), m.group(2)
        argv = [traction, "netplay", "join", "127.0.0.1:" + port, "--dump-dir", work] + j.replace("{port}", port).split()
        pending.append((t0 + delay, "join%d" % (i + 1), argv))
    for h in hostile:
        kind, count = h.split(":")
        pending.append((t0 + 0.2, "hostile_" + kind, [hostile_bin, "127.0.0.1", port, kind, count]))
    timed_out = False
    while True:
        now = time.time()
        for item in list(pending):
            if item[0] <= now:
                start(item[1], item[2])
                pending.remove(item)
        if not pending and all(p.poll() is not None for p, _ in procs.values()):
            break
        if now > deadline:
            timed_out = True
            for role, (p, _) in procs.items():
                if p.poll() is None:
                    os.kill(p.pid, signal.SIGKILL)
                    p.wait()
            break
        time.sleep(0.02)

    ok = True
    hashes = {}
    outputs = {}
    for role, (p, log) in procs.items():
        log.seek(0)
        text = log.read()
        outputs[role] = text
        print("==== %s (exit %s)" % (role, p.returncode))
        print(text.rstrip())
        want = expect_exit.get(role, 0)
        if p.returncode != want:
            print("FAIL: %s exited %s, expected %s" % (role, p.returncode, want))
            ok = False
        m = re.findall(r"^state hash ([0-9a-f]{16}), desyncs (\d+), rollbacks (\d+), max depth (\d+), stalled frames (\d+)$", text, re.M)
        if role.startswith("hostile"):
            continue
        if not m:
            if want == 0:
                print("FAIL: %s printed no end line" % role)
                ok = False
            continue
        h, desyncs, rollbacks, depth, stalled = m[-1]
        if int(desyncs) != 0 and want == 0:
            print("FAIL: %s reports %s desyncs" % (role, desyncs))
            ok = False
        if role not in no_hash and want == 0:
            hashes[role] = h
        if want == 0 and role != "host" or role == "host":
            if int(rollbacks) < min_rollbacks and want == 0:
                print("FAIL: %s rolled back %s times, expected at least %d" % (role, rollbacks, min_rollbacks))
                ok = False
    if timed_out:
        print("FAIL: the deadline of %.0f s passed; processes killed" % timeout)
        ok = False
    if len(set(hashes.values())) > 1:
        print("FAIL: the peers end at different hashes: %s" % hashes)
        ok = False
    host_text = outputs.get("host", "")
    # Every datagram a raw attacker sent is counted by the host as dropped.
    sent = sum(int(n) for role, text in outputs.items() if role.startswith("hostile")
               for n in re.findall(r"^hostile: sent (\d+) datagrams", text, re.M))
    dropped = re.findall(r"^netplay host: dropped (\d+) ", host_text, re.M)
    if sent and (not dropped or int(dropped[-1]) < sent):
        print("FAIL: the host counted %s dropped, the attackers sent %d datagrams" % (dropped[-1] if dropped else "none", sent))
        ok = False
    for pattern in expect_text:
        role, _, regex = pattern.partition(":")
        if not re.search(regex, outputs.get(role, ""), re.M):
            print("FAIL: %s's output has no line matching %r" % (role, regex))
            ok = False
    seats = re.findall(r"^netplay host: seats (.*)$", host_text, re.M)
    for seat, kind in expect_seat:
        line = seats[-1] if seats else ""
        if not re.search(r"(^|, )%d %s\b" % (seat, kind), line):
            print("FAIL: the host's seat %d is not a %s at the end: %s" % (seat, kind, line))
            ok = False
    print("run_match: %s, %d peers at hash %s" % ("OK" if ok else "FAILED", len(hashes), ",".join(sorted(set(hashes.values())))))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
