"""Where orbgpu-evaluate's deterministic work (the --sequential runs) runs: on a pool of workers, so
that it shares the cores; cli._run_plan runs the threaded runs on its own thread, never beside
the pool's work."""

import os
from concurrent.futures import Future, ThreadPoolExecutor


def available_cores() -> int:
    """The cores this process may run on (its affinity, where the system tells it)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


class Scheduler:
    """Up to `jobs` calls at once, in the order submitted. Each call runs tools as subprocesses, so
    the pool's threads only wait for them."""

    def __init__(self, jobs: int):
        if jobs < 1:
            raise ValueError(f"jobs must be at least 1, not {jobs}")
        self.jobs = jobs
        self._pool = ThreadPoolExecutor(max_workers=jobs, thread_name_prefix="orbgpu-evaluate")

    def submit(self, call, *args) -> Future:
        return self._pool.submit(call, *args)

    def close(self) -> None:
        """Waits for the calls under way (an interrupted run's tools were interrupted too) and drops
        those not started."""
        self._pool.shutdown(wait=True, cancel_futures=True)
