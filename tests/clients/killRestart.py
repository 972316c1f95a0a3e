"""Kill -9 a writing sphFoam run at random moments, restart it each time from
latestTime, and check that the final cloud is bitwise that of a straight run
and that no restart generated particles.

    python3 killRestart.py STRAIGHT KILLED [--kills 10] [--seed S]

STRAIGHT and KILLED are two identical copies of a case with its mesh,
startFrom latestTime and writeControl timeStep (no time-step adjustment to
write times, so a restart from an exact cloud is exact: ascii at
writePrecision 17 and timePrecision 17 round-trip every double).

Each cycle starts sphFoam and sends SIGKILL after a random delay. When the
latest time's cloud is incomplete (the kill hit a write), a plain restart
must stop with the fatal error that names the missing files and the last
complete time; the cycle then restarts with -fallbackToLastComplete. After
the kills the run is finished, and the end time's cloud files must equal the
straight run's byte for byte.
"""
import argparse
import glob
import os
import random
import re
import signal
import subprocess
import sys
import time

from sphfoam.foamcase import latest_time


def start(case, log, fallback):
    cmd = ['sphFoam'] + (['-fallbackToLastComplete'] if fallback else [])
    env = dict(os.environ, PWD=os.path.abspath(case))
    return subprocess.Popen(cmd, cwd=case, env=env, stdout=open(log, 'w'),
                            stderr=subprocess.STDOUT, start_new_session=True)


def fail(msg):
    print('FAIL:', msg)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('straight')
    ap.add_argument('killed')
    ap.add_argument('--kills', type=int, default=10)
    ap.add_argument('--seed', type=int, default=None)
    ap.add_argument('--max-delay', type=float, default=None,
                    help='longest delay before a kill (s); default 40 %% of the straight run')
    args = ap.parse_args()
    seed = args.seed if args.seed is not None else int(time.time())
    rng = random.Random(seed)
    print('seed', seed)

    t0 = time.time()
    if subprocess.call(['sphFoam'], cwd=args.straight,
                       env=dict(os.environ, PWD=os.path.abspath(args.straight)),
                       stdout=open(os.path.join(args.straight, 'log.sphFoam'), 'w'),
                       stderr=subprocess.STDOUT):
        fail('straight run failed')
    wall = time.time() - t0
    end = latest_time(args.straight)
    print('straight run: %.2f s wall, end time %s' % (wall, end))
    maxDelay = args.max_delay or 0.4*wall

    logs = []
    kills = refused = 0
    cycle = 0
    fallback = False
    while kills < args.kills and cycle < 10*args.kills:
        cycle += 1
        log = os.path.join(args.killed, 'log.cycle%02d' % cycle)
        logs.append(log)
        proc = start(args.killed, log, fallback)
        delay = rng.uniform(0.1, maxDelay)
        try:
            rc = proc.wait(timeout=delay)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            kills += 1
            fallback = False
            print('cycle %2d: killed after %.2f s, latest time %s'
                  % (cycle, delay, latest_time(args.killed)))
            continue
        text = open(log).read()
        if rc != 0 and 'Cannot restart cloud' in text:
            # The kill hit a write: the refusal must say what and where
            if not re.search(r'Missing:\s*\n\s+\S+/lagrangian/sphCloud/\S+', text):
                fail('refusal does not name the missing files:\n' + text[-1500:])
            if 'Last complete time:' not in text:
                fail('refusal does not name the last complete time')
            refused += 1
            fallback = True
            print('cycle %2d: restart refused (incomplete cloud at %s), falling back'
                  % (cycle, latest_time(args.killed)))
            continue
        if rc != 0:
            fail('sphFoam failed (rc %d), log %s:\n%s' % (rc, log, text[-1500:]))
        print('cycle %2d: run finished before the kill' % cycle)
        break

    # Finish the run
    for fb in (False, True):
        log = os.path.join(args.killed, 'log.final%s' % ('.fallback' if fb else ''))
        logs.append(log)
        rc = start(args.killed, log, fb).wait()
        if rc == 0:
            break
        if fb or 'Cannot restart cloud' not in open(log).read():
            fail('final run failed, log ' + log)
        refused += 1

    # Generating is right only until a run has written its first cloud
    # (the constructor writes it before the time loop starts)
    started = False
    for log in logs:
        text = open(log).read()
        if 'generating particles' in text and started:
            fail('a restart generated particles: ' + log)
        if started and 'Starting time loop' in text and 'reading' not in text:
            fail('a restart did not read the cloud: ' + log)
        started = started or 'Starting time loop' in text

    print('%d kills, %d refused restarts of an incomplete cloud, %d set aside'
          % (kills, refused, len(glob.glob(os.path.join(args.killed, '*.incomplete*')))))
    if kills < args.kills:
        fail('only %d kills: the run is too short for the delays' % kills)

    if latest_time(args.killed) != end:
        fail('killed run ends at %s, straight run at %s' % (latest_time(args.killed), end))
    cloud = os.path.join('lagrangian', 'sphCloud')
    for f in sorted(os.listdir(os.path.join(args.straight, end, cloud))):
        a = open(os.path.join(args.straight, end, cloud, f), 'rb').read()
        b = open(os.path.join(args.killed, end, cloud, f), 'rb').read()
        if a != b:
            fail('%s/%s/%s differs from the straight run' % (end, cloud, f))
    print('end time %s: every cloud file equals the straight run\'s byte for byte' % end)


if __name__ == '__main__':
    main()
