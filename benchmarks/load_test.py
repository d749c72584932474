"""Many users at once: the app under gunicorn with several workers, driven by many concurrent
clients the way browsers drive it, each with a design of its own (issue 5's load test).

    .venv/bin/python benchmarks/load_test.py [--workers 4] [--clients 30] [--requests 20] [--time-limit 60]
        [--kill-worker-after S] [--checkout PATH] [--quick]

Starts gunicorn on a free 127.0.0.1 port (killed at the end), waits until it answers, lets every
client load the page and then take its steps with no pause between them (a student dragging a
slider). The page draws a rate move itself, so a move costs the server only the callbacks that
follow it (the read-outs and the share link, posted with the new design); every
--redraw-every'th step changes the magnitude scale instead, which the server redraws
(`update_plots`, then those followers). Prints steps and requests per second; the median and
95th-percentile server time of a move (the followers' round trips) and of a redraw
(`update_plots` and then the followers, and `update_plots` alone); the errors; and whether every
client got its own design's numbers back. Bounded in count (clients x requests) and in time
(--time-limit, a hard stop). Exits non-zero on any error or mismatch. The tests run a short form
(tests/test_load.py).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the checkout, installed or not

from load_driver import gunicorn_server, run_load


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--workers", type=int, default=4, help="gunicorn sync workers (default 4)")
    parser.add_argument("--clients", type=int, default=30, help="concurrent clients (default 30)")
    parser.add_argument("--requests", type=int, default=20, help="steps (moves and redraws) per client (default 20)")
    parser.add_argument("--time-limit", type=float, default=60.0, help="hard stop, seconds (default 60)")
    parser.add_argument(
        "--redraw-every", type=int, default=10, help="every Nth step changes the scale: a server redraw (default 10)"
    )
    parser.add_argument(
        "--kill-worker-after",
        type=float,
        default=None,
        metavar="S",
        help="SIGKILL one worker this many seconds into the run: it may cost the request it held, "
        "and the pool must be back at full strength after",
    )
    parser.add_argument(
        "--checkout",
        type=Path,
        default=None,
        help="serve another checkout's app (e.g. the main branch's), driven by these clients",
    )
    parser.add_argument("--quick", action="store_true", help="a short run: 20 clients x 10 steps")
    args = parser.parse_args()
    if args.quick:
        args.clients, args.requests = 20, 10
    checkout = (args.checkout or Path(__file__).resolve().parents[1]).resolve()
    print(f"the app of {checkout}; load average at the start: {_load()}")
    with gunicorn_server(workers=args.workers, checkout=checkout) as server:
        report = run_load(
            server,
            clients=args.clients,
            requests_per_client=args.requests,
            time_limit_s=args.time_limit,
            redraw_every=args.redraw_every,
            kill_after_s=args.kill_worker_after,
        )
    print(report.summary())
    print(f"  load average at the end: {_load()} ({os.cpu_count()} cores)")
    print("OK" if report.ok else "FAILED")
    return 0 if report.ok else 1


def _load() -> str:
    return ", ".join(f"{value:.2f}" for value in os.getloadavg())


if __name__ == "__main__":
    sys.exit(main())
