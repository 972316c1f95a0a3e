"""Comparisons of runs with experiments: damBreak (Martin & Moyce, the
surge front and column height) and damBreakPressure (the MARIN dam break's
wall pressure and water heights against Buchner and Zhou et al.)."""
