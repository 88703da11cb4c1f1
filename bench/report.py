#!/usr/bin/env python3
"""Turns orbgpu_bench's JSON (--benchmark_out) into the Markdown tables of bench/RESULTS.md:
each GPU figure next to the CPU figure measured in the same run, with ratios.

usage: bench/report.py BENCH_JSON [GPU_NAME]
"""
import json
import re
import sys


def main():
    data = json.load(open(sys.argv[1]))
    gpu = sys.argv[2] if len(sys.argv) > 2 else "unknown GPU"
    ctx = data.get("context", {})
    rows = {}
    for b in data["benchmarks"]:
        m = re.match(r"(EndToEnd|Throughput|CudaStage)/([^/]+)/([^/]+)(?:/(\d+))?", b["name"])
        if not m or b.get("error_occurred"):
            continue
        kind, what, res, arg = m.groups()
        unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
        ms = b["real_time"] * unit
        rows.setdefault(res, {})[(kind, what, arg)] = (ms, b)

    print(f"Machine: {ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPU cores at "
          f"{ctx.get('mhz_per_cpu', '?')} MHz; GPU: {gpu}; run {ctx.get('date', '?')}.\n")
    print("| resolution | Reference, 1 thread | Portable, 1 thread | Cuda frame | speed-up vs 1 thread "
          "| Cuda stereo pair | Reference, all cores (frames/s) | Cuda, 8 streams (frames/s) |")
    print("|---|---|---|---|---|---|---|---|")
    for res, r in rows.items():
        ref = r.get(("EndToEnd", "Reference_1thread", None))
        if not ref:
            continue
        port = r.get(("EndToEnd", "Portable_1thread", None))
        gpu_f = r.get(("EndToEnd", "Cuda_frame", None))
        stereo = r.get(("EndToEnd", "Cuda_stereo", None))
        allc = r.get(("Throughput", "Reference_allcores", None))
        thr = r.get(("Throughput", "Cuda_streams", "8"))
        fmt = lambda v: f"{v[0]:.3f} ms" if v else "-"
        ratio = f"{ref[0] / gpu_f[0]:.1f}x" if gpu_f else "-"
        fps = lambda v: f"{v[1]['fps']:.0f}" if v and "fps" in v[1] else "-"
        print(f"| {res} | {fmt(ref)} | {fmt(port)} | {fmt(gpu_f)} | {ratio} | {fmt(stereo)} | {fps(allc)} | {fps(thr)} |")

    stages = [(res, r) for res, r in rows.items() if any(k[0] == "CudaStage" for k in r)]
    if stages:
        names = []
        for _, r in stages:
            for k in r:
                if k[0] == "CudaStage" and k[1] not in names:
                    names.append(k[1])
        print("\nPer-stage device time of one frame (CUDA events, mean of 50 frames), microseconds:\n")
        print("| stage | " + " | ".join(res for res, _ in stages) + " |")
        print("|---|" + "---|" * len(stages))
        for n in names:
            cells = []
            for _, r in stages:
                v = r.get(("CudaStage", n, None))
                cells.append(f"{v[0] * 1e3:.1f}" if v else "-")
            print(f"| {n} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
