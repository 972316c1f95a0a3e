"""sphFoam's post-processing helpers: readers of the solver's and the
experiments' files, the figures taken off their time series, and the
comparisons behind bin/sphDamBreakCompare and bin/sphPressureCompare.

    csvio        CSV readers (function objects, benchmarks, data/validation)
    series       interpolation, moving averages, window means, arrival,
                 impact, peak and RMS figures of a time series
    foamcase     time directories, ascii fields and clouds, .vtp/.pvd and
                 the function objects' postProcessing/ output
    experiments  readers of data/validation
    validation   the dam-break and MARIN wall-pressure comparisons
    pictures     cloud snapshots and free-surface panels

Put on PYTHONPATH by etc/bashrc; its tests: /usr/bin/python3 -m pytest -q python/tests
"""
