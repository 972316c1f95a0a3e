"""Are two ascii volFields' internal values the same, value by value (the
files may differ in their headers or boundary layout after
reconstructPar)?

    python3 sameFields.py FIELD_A FIELD_B"""
import re
import sys


def internal(path):
    text = open(path).read()
    m = re.search(r'internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\n\)\s*;', text, re.S)
    if not m:
        m2 = re.search(r'internalField\s+uniform\s+([^;]+);', text)
        if not m2:
            sys.exit(path + ': no internalField')
        return ['uniform ' + m2.group(1).strip()]
    body = m.group(3)
    if m.group(1) == 'scalar':
        return [float(v) for v in body.split()]
    return [tuple(map(float, t)) for t in re.findall(r'\(([^ ()]+) ([^ ()]+) ([^ ()]+)\)', body)]


a, b = internal(sys.argv[1]), internal(sys.argv[2])
if len(a) != len(b):
    sys.exit('%s: %d values against %d' % (sys.argv[2], len(b), len(a)))
bad = sum(1 for x, y in zip(a, b) if x != y)
if bad:
    sys.exit('%s: %d of %d values differ' % (sys.argv[2], bad, len(a)))
print('%s: %d values the same' % (sys.argv[2], len(a)))
