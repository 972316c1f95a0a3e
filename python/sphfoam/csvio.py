"""Readers of the comma-separated files the function objects, the benchmarks
and data/validation write: '#' lines are comments (the function objects put
the probe positions there), the first other line names the columns."""

import csv


def _uncommented(f):
    return (line for line in f if not line.startswith('#'))


def read_columns(path):
    """{column name: [float, ...]} of a CSV of numbers"""
    head, rows = read_rows(path)
    data = [list(map(float, r)) for r in rows]
    return {h: [r[i] for r in data] for i, h in enumerate(head)}


def read_rows(path):
    """(column names, rows of strings) of a CSV, empty rows left out"""
    with open(path) as f:
        rows = [r for r in csv.reader(_uncommented(f))]
    return rows[0], [r for r in rows[1:] if r]


def read_dicts(path):
    """Rows of a CSV as {column name: string}"""
    with open(path) as f:
        return list(csv.DictReader(_uncommented(f)))


def read_sampled(path):
    """A function object's CSV: (its '#' lines, the column names, rows of
    floats)"""
    header, names, rows = [], None, []
    with open(path) as f:
        for line in f:
            if line.startswith('#'):
                header.append(line)
            elif names is None:
                names = line.strip().split(',')
            else:
                rows.append([float(x) for x in line.split(',')])
    return header, names, rows
