#!/usr/bin/env python3
"""Copy a solver's output to a log file and time its time loop.

Usage: command | stamp.py LOG STEPFILE

Writes to STEPFILE the seconds between the solver's "Starting time loop" line
(the set-up done: mesh, fields, particles read and located) and its "End" line
(the last time step and its writes done), as read from the pipe. Neither the
start of the processes (mpirun, MPI's own set-up) nor their end is in it, which
a run of hours pays once and this benchmark's 0.02 s pays in a few per cent of
its time.
"""
import sys
import time

log_path, step_path = sys.argv[1], sys.argv[2]
start = end = None
with open(log_path, "w") as log:
    for line in sys.stdin:
        now = time.monotonic()
        log.write(line)
        text = line.strip()
        if start is None and text == "Starting time loop":
            start = now
        elif start is not None and text == "End":
            end = now
with open(step_path, "w") as out:
    if start is None or end is None:
        out.write("nan\n")
    else:
        out.write("%.3f\n" % (end - start))
