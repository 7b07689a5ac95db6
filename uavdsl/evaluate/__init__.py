"""Evaluation at scale: generated suites, every run planned and simulated, summaries and reports.

The stage after ``render`` and before ``cli``. Modules, one concern each:

    generate    seeded scenario families written as mission text (no grammar needed)
    runs        one run: its inputs (RunSpec), its key, the task that gives its row
    pipeline    the only calls into the front end, the planner and the simulator
    engines     local worker processes, or a Dask distributed cluster
    store       finished rows on disk, keyed by their inputs (resume)
    evaluation  the driver: suite -> runs -> rows in task order
    tables      CSV, JSON Lines, Parquet
    summary     per-arm statistics, changes against the baselines, bootstrap intervals
    report      HTML / Markdown report with plots (matplotlib)
"""
