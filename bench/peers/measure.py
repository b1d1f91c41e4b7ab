"""Run one command under GNU time and a hard timeout; read back wall time, CPU time and peak memory.

The command runs as `/usr/bin/time -v -o TIMEFILE timeout -k 10 T CMD...`: `timeout` kills the
whole process group of a run that exceeds T seconds (KILL 10 s after TERM), and GNU time's peak
RSS of `timeout` includes its waited-for children, i.e. the mesher (and a Python interpreter,
for Netgen).
"""
import os
import re
import subprocess
import time

TIMEOUT_EXIT = 124   # timeout(1): the command was stopped by TERM
KILLED_EXIT = 137    # timeout(1) -k: it had to be KILLed


def _elapsed_seconds(text):
    """'h:mm:ss' or 'm:ss.ss' -> seconds."""
    total = 0.0
    for part in text.split(":"):
        total = total * 60 + float(part)
    return total


def parse_gnu_time(path):
    fields = {}
    with open(path) as f:
        for line in f:
            if ":" in line:
                key, _, value = line.strip().rpartition(": ")
                fields[key.strip()] = value.strip()
    wall = fields.get("Elapsed (wall clock) time (h:mm:ss or m:ss)")
    return {
        "wall_s": _elapsed_seconds(wall) if wall else None,
        "cpu_s": float(fields.get("User time (seconds)", "nan")) + float(fields.get("System time (seconds)", "nan")),
        "peak_kb": int(fields["Maximum resident set size (kbytes)"]) if "Maximum resident set size (kbytes)" in fields else None,
        "exit_code": int(fields["Exit status"]) if "Exit status" in fields else None,
    }


def run_measured(argv, timeout_s, cwd, log_path):
    """Returns the GNU time fields plus 'timed_out'. The log gets the command's stdout and stderr."""
    time_file = os.path.join(cwd, "time.txt")
    if os.path.exists(time_file):
        os.remove(time_file)
    full = ["/usr/bin/time", "-v", "-o", time_file, "timeout", "-k", "10", str(int(timeout_s))] + list(argv)
    env = dict(os.environ, OMP_NUM_THREADS="1", TBB_NUM_THREADS="1")
    started = time.time()
    with open(log_path, "w") as log:
        log.write("$ " + " ".join(argv) + "\n")
        log.flush()
        try:
            proc = subprocess.run(full, cwd=cwd, stdout=log, stderr=subprocess.STDOUT, env=env,
                                  timeout=timeout_s + 60)
            returncode = proc.returncode
        except subprocess.TimeoutExpired:  # only if timeout(1) itself failed to stop the run
            returncode = KILLED_EXIT
    result = {"wall_s": time.time() - started, "cpu_s": None, "peak_kb": None, "exit_code": returncode}
    if os.path.exists(time_file):
        parsed = parse_gnu_time(time_file)
        result.update({k: v for k, v in parsed.items() if v is not None})
    result["timed_out"] = result["exit_code"] in (TIMEOUT_EXIT, KILLED_EXIT)
    return result


def last_error_line(log_path):
    """The last line of a run's log that looks like an error, for the status column."""
    pattern = re.compile(r"error|exception|abort|fail|terminate|not |cannot|assert", re.IGNORECASE)
    try:
        with open(log_path, errors="replace") as f:
            lines = [l.strip() for l in f if l.strip()]
    except OSError:
        return ""
    for line in reversed(lines[1:]):
        if pattern.search(line):
            return line[:200]
    return lines[-1][:200] if len(lines) > 1 else ""
