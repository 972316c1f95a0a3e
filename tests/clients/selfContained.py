"""The project stands alone: no tracked file refers to a folder beside the
project (the shared folder next to a developer's checkout is not on a user's
machine). Checks itself first on files it writes, so that it cannot pass by
finding nothing.

    python3 selfContained.py PROJECT_DIR"""
import os
import re
import subprocess
import sys
import tempfile

# Built from pieces so that this file does not match itself (nor a plain
# grep for the folder's name)
SIBLING = 'sha' + 'red'
OUTSIDE = re.compile(r'\.\.[/\\]+' + SIBLING + r'\b|SPHFOAM_DIR[}"]?/\.\.' + r'[/\\]'
                     + r"|'\.\.',\s*'\.\.',\s*'" + SIBLING)


def tracked(project):
    out = subprocess.run(['git', '-C', project, 'ls-files', '-z'],
                         capture_output=True, check=True).stdout
    return [f for f in out.decode().split('\0') if f]


def offenders(root, files):
    bad = []
    for f in files:
        path = os.path.join(root, f)
        if not os.path.isfile(path):
            continue
        with open(path, 'rb') as fh:
            text = fh.read()
        if b'\0' in text[:8192]:
            continue                    # binary (pictures)
        for n, line in enumerate(text.decode('utf-8', 'replace').splitlines(), 1):
            if OUTSIDE.search(line):
                bad.append('%s:%d: %s' % (f, n, line.strip()[:120]))
    return bad


def self_check():
    samples = {
        'a.sh': 'cp ../' + SIBLING + '/data/x.csv .\n',
        'b.sh': 'v=${SPHFOAM_' + 'DIR}/../data\n',
        'c.py': "os.path.join(here, '..', '..', '" + SIBLING + "', 'data')\n",
        'clean.sh': 'cp data/validation/x.csv .  # shared by the tutorials\n',
    }
    with tempfile.TemporaryDirectory() as d:
        for name, text in samples.items():
            open(os.path.join(d, name), 'w').write(text)
        found = {b.split(':')[0] for b in offenders(d, list(samples))}
    if found != {'a.sh', 'b.sh', 'c.py'}:
        print('FAIL: self-check found', sorted(found))
        sys.exit(1)


def main():
    project = os.path.abspath(sys.argv[1])
    self_check()
    files = tracked(project)
    bad = offenders(project, files)
    for b in bad:
        print(b)
    print('%d tracked files, %d references outside the project' % (len(files), len(bad)))
    sys.exit(1 if bad else 0)


if __name__ == '__main__':
    main()
