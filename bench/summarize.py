#!/usr/bin/env python3
"""Post-processing for bench/run-all.sh (standard library only).

  summarize.py ncu TAG NCU_OUTPUT BENCH_JSONL   prints one "ncu" JSON line: the FP64 instruction
      counts of the profiled bench_propagate_kernel launch (ncu --csv output) divided by the
      trajectory steps of that run (the bench's own JSON line for it)
  summarize.py e2e TIMES_FILE JSON_DIR          prints the end-to-end JSON lines from the
      `eglider run` wall times (lines "backend index rc t0 t1 samples") and their --json outputs
  summarize.py sass < cuobjdump -sass output     prints one "sass-static" JSON line per
      bench_propagate_kernel instantiation: static counts of FP64 and local-memory instructions
  summarize.py summary BENCH_JSONL              prints summary.md
"""
import csv
import json
import math
import os
import re
import statistics
import sys

NCU_METRICS = {
    "sm__sass_thread_inst_executed_op_dadd_pred_on.sum": "dadd",
    "sm__sass_thread_inst_executed_op_dmul_pred_on.sum": "dmul",
    "sm__sass_thread_inst_executed_op_dfma_pred_on.sum": "dfma",
}
H100_SXM_FP64_PEAK = 33.5e12  # docs/performance-notes: non-tensor FP64, 132 SMs at 1.98 GHz


def read_jsonl(path):
    records = []
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            line = line.strip()
            if not line.startswith("{"):
                continue
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError:
                continue
    return records


def parse_number(text):
    return float(text.replace(",", "").strip())


def ncu_command(tag, ncu_output, bench_jsonl):
    """Sums each metric over the rows of the ncu CSV (one kernel launch is profiled)."""
    counts = {}
    header = None
    with open(ncu_output, encoding="utf-8", errors="replace") as f:
        rows = [r for r in csv.reader(line for line in f if line.startswith('"'))]
    for row in rows:
        if "Metric Name" in row and "Metric Value" in row:
            header = row
            continue
        if header is None or len(row) != len(header):
            continue
        name = row[header.index("Metric Name")]
        if name in NCU_METRICS:
            try:
                value = parse_number(row[header.index("Metric Value")])
            except ValueError:
                continue
            key = NCU_METRICS[name]
            counts[key] = counts.get(key, 0.0) + value
    runs = [r for r in read_jsonl(bench_jsonl) if "traj_steps" in r and "skipped" not in r]
    if not runs or len(counts) != 3:
        print(json.dumps({"workload": tag.split(":")[0], "variant": tag.split(":")[1],
                          "backend": "ncu", "n": 0,
                          "skipped": "ncu gave no FP64 counters (see run-all.log)"}))
        return
    run = runs[-1]
    trials = run["traj_steps"] + run.get("rejected_steps", 0.0)
    flops = counts["dadd"] + counts["dmul"] + 2.0 * counts["dfma"]
    out = {
        "workload": run["workload"], "variant": run["variant"], "backend": "ncu", "n": run["n"],
        "steps_per_traj": run.get("steps_per_traj"), "profiled_trials": trials,
        "dadd": counts["dadd"], "dmul": counts["dmul"], "dfma": counts["dfma"],
        "flops_per_step_ncu": flops / trials if trials else None,
        "card": run.get("card"), "git_sha": run.get("git_sha"), "date": run.get("date"),
    }
    print(json.dumps(out))


def e2e_command(times_file, json_dir):
    runs = {}
    with open(times_file, encoding="utf-8") as f:
        for line in f:
            parts = line.split()
            if len(parts) != 6:
                continue
            backend, index, rc, t0, t1, samples = parts
            runs.setdefault((backend, int(samples)), []).append(
                (int(index), int(rc), float(t1) - float(t0)))
    for (backend, samples), items in sorted(runs.items()):
        ok = [(i, wall) for i, rc, wall in items if rc == 0]
        timed = [wall for i, wall in ok if i > 0] or [wall for i, wall in ok]
        internal = []
        info = {}
        for i, _ in ok:
            path = os.path.join(json_dir, f"e2e-{backend}-{i}.json")
            try:
                with open(path, encoding="utf-8") as f:
                    info = json.load(f)
                if i > 0 or len(ok) == 1:
                    internal.append(info.get("runtime_s", float("nan")))
            except (OSError, json.JSONDecodeError):
                pass
        rec = {"workload": "E2E", "variant": "default-campaign", "backend": f"eglider-run-{backend}",
               "n": samples,
               "timing": "wall clock of the whole `eglider run --json` process (startup, field, "
                         "sampling, transfers, results file); run 0 is the untimed warm-up"}
        if not timed:
            rec["skipped"] = "eglider run failed: " + ", ".join(
                f"run {i} exit {rc}" for i, rc, _ in items)
        else:
            rec.update({
                "repeats": len(timed), "time_s": statistics.median(timed),
                "time_s_min": min(timed), "time_s_max": max(timed), "times_s": timed,
                "cold_run_s": next((wall for i, wall in ok if i == 0), None),
                "engine_runtime_s_median": statistics.median(internal) if internal else None,
                "samples_per_s": samples / statistics.median(timed),
                "device": info.get("device"), "outcomes": info.get("outcomes"),
                "hold_probability": info.get("hold_probability"),
            })
        print(json.dumps(rec))


SASS_OPCODES = ("DFMA", "DADD", "DMUL", "MUFU", "LDL", "STL", "TEX", "TLD", "LDG", "STG", "BRA")


def kernel_label(mangled):
    """bench_propagate_kernel<Field, qm, trajectory, rk4_only> from its Itanium mangled name."""
    m = re.search(r"bench_propagate_kernelINS_(\d+)", mangled)
    if not m:
        return None
    length = int(m.group(1))
    field = mangled[m.end():m.end() + length]
    flags = re.findall(r"Lb([01])E", mangled[m.end() + length:])[:3]
    if len(flags) != 3:
        return None
    names = ("per-sample-qm", "trajectory", "rk4-only")
    on = [n for n, f in zip(names, flags) if f == "1"]
    return field + ("+" + "+".join(on) if on else "")


def sass_command(stream):
    current, counts = None, None
    results = []
    for line in stream:
        if "Function :" in line:
            if current:
                results.append((current, counts))
            current = kernel_label(line.split("Function :", 1)[1].strip())
            counts = dict.fromkeys(SASS_OPCODES, 0)
            continue
        if current is None:
            continue
        m = re.match(r"\s*/\*[0-9a-f]{4,}\*/\s+(?:@!?U?P\w+\s+)?([A-Z][A-Z0-9]*)", line)
        if m and m.group(1) in counts:
            counts[m.group(1)] += 1
    if current:
        results.append((current, counts))
    for label, c in results:
        print(json.dumps({"workload": "*", "variant": label, "backend": "sass-static", "n": 0,
                          **{k.lower(): v for k, v in c.items()}}))


# --------------------------------------------------------------------------------------------
# summary.md


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if isinstance(x, str):
        return x
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, int):
        return f"{x:,}"
    if abs(x) >= 1e4 or (abs(x) < 1e-2 and x != 0):
        return f"{x:.{digits}e}"
    return f"{x:.{digits}g}"


def pct(x):
    return "-" if x is None else f"{100.0 * x:.1f}%"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        out.append("| " + " | ".join(fmt(c) if not isinstance(c, str) else c for c in r) + " |")
    return "\n".join(out)


def summary_command(path):
    recs = read_jsonl(path)
    done = [r for r in recs if "skipped" not in r]
    skipped = [r for r in recs if "skipped" in r]
    ncu = {(r["workload"], r["variant"]): r for r in done if r.get("backend") == "ncu"}

    def find(workload, variant, backend, n=None):
        hits = [r for r in done if r.get("workload") == workload and r.get("variant") == variant
                and r.get("backend") == backend and (n is None or r.get("n") == n)]
        if n is None and hits:
            return max(hits, key=lambda r: r.get("n", 0))
        return hits[-1] if hits else None

    def rate(r):
        return r.get("traj_steps_per_s") if r else None

    first = next((r for r in done if r.get("sm_count")),
                 next((r for r in done if r.get("card")), {}))
    peak = first.get("fp64_peak_flops") or H100_SXM_FP64_PEAK
    lines = ["# eglider benchmark summary", ""]
    lines.append(f"- card: {first.get('card', '?')} ({first.get('sm_count', '?')} SMs, "
                 f"{first.get('sm_clock_mhz', '?')} MHz), CUDA runtime "
                 f"{first.get('cuda_runtime', '?')}, driver {first.get('cuda_driver', '?')}")
    lines.append(f"- FP64 peak used: {peak / 1e12:.2f} TFLOP/s (SMs x clock x 64 FMA x 2; the "
                 f"H100 SXM figure is 33.5); DRAM {fmt(first.get('memory_bandwidth_bytes_s'))} B/s")
    lines.append(f"- host: {first.get('host_cpu', '?')}, {first.get('host_logical_cpus', '?')} "
                 f"threads, {first.get('host_physical_cores', '?')} physical cores")
    lines.append(f"- commit {first.get('git_sha', '?')}, {first.get('build_type', '?')} build, "
                 f"run {first.get('date', '?')}")
    lines.append("- times: median of the timed repeats after warm-up; GPU kernels with CUDA "
                 "events, CPU and product calls with a wall clock")
    lines.append("")

    # Per-variant table at N = 1e6.
    n_ref = 1000000
    lines.append(f"## GPU workloads at N = {n_ref:,}")
    lines.append("")
    rows = []
    for r in done:
        if r.get("n") != n_ref or r.get("backend") not in ("eglider-gpu", "odeint-thrust",
                                                           "eglider-engine-gpu",
                                                           "eglider-gpu-product-call"):
            continue
        n = ncu.get((r["workload"], r["variant"])) if r.get("backend") == "eglider-gpu" else None
        flops_step = n.get("flops_per_step_ncu") if n else r.get("flops_per_step_est")
        source = "ncu" if n else ("est" if flops_step else "-")
        trials = r.get("traj_steps", 0) + r.get("rejected_steps", 0)
        fp64 = trials * flops_step / r["time_s"] if flops_step and r.get("time_s") else None
        rows.append([r["workload"], r["variant"], r["backend"], r.get("traj_steps_per_s"),
                     r.get("rhs_evals_per_s"), fmt(flops_step, 4) + f" ({source})",
                     fp64, pct(fp64 / peak if fp64 else None), r.get("registers", "-"),
                     pct(r.get("occupancy")) if r.get("occupancy") else "-",
                     r.get("device_bytes_per_sample", "-")])
    lines.append(table(["workload", "variant", "backend", "traj-steps/s", "RHS/s",
                        "FP64 flops/step", "FP64 FLOP/s", "of peak", "regs", "occupancy",
                        "B/sample"], rows))
    lines.append("")

    # Ratios and targets.
    lines.append(f"## Ratios at N = {n_ref:,} (targets: >= 20x the CPU backend, >= 40x "
                 "odeint+Thrust, >= 60% of FP64 peak)")
    lines.append("")
    rows = []
    pairs = [
        ("W1", "uniform/clustered", "W1", "uniform/clustered", "uniform/clustered"),
        ("W2(b)", "precise/study/clustered", "W2", "grid-fp64/study/clustered",
         "precise/study/clustered"),
    ]
    for label, gpu_variant, workload, cpu_variant, odeint_variant in pairs:
        g = find(workload, gpu_variant, "eglider-gpu", n_ref)
        cpu = find(workload, cpu_variant, "eglider-cpu")
        od = find(workload, odeint_variant, "odeint-thrust", n_ref)
        n = ncu.get((workload, gpu_variant))
        flops_step = n.get("flops_per_step_ncu") if n else (g or {}).get("flops_per_step_est")
        frac = (rate(g) * flops_step / peak) if (g and flops_step) else None
        r_cpu = rate(g) / rate(cpu) if g and cpu else None
        r_od = rate(g) / rate(od) if g and od else None
        rows.append([label, rate(g), rate(cpu), r_cpu,
                     "pass" if r_cpu and r_cpu >= 20 else ("FAIL" if r_cpu else "-"),
                     rate(od), r_od, "pass" if r_od and r_od >= 40 else ("FAIL" if r_od else "-"),
                     pct(frac) + (" (ncu)" if n else " (est)" if frac else ""),
                     "pass" if frac and frac >= 0.6 else ("FAIL" if frac else "-")])
    eg = find("W2", "engine/precise/study/default-campaign-rk4", "eglider-engine-gpu", n_ref)
    ec = find("W2", "engine/precise/study/default-campaign-rk4", "eglider-engine-cpu")
    rows.append(["engine (campaign, RK4)", rate(eg), rate(ec),
                 rate(eg) / rate(ec) if eg and ec else None,
                 "pass" if eg and ec and rate(eg) / rate(ec) >= 20 else ("FAIL" if eg and ec
                                                                         else "-"),
                 None, None, "-", "-", "-"])
    lines.append(table(["workload", "GPU traj-steps/s", "CPU traj-steps/s", "GPU/CPU", "20x",
                        "odeint traj-steps/s", "GPU/odeint", "40x", "FP64 of peak", "60%"],
                       rows))
    lines.append("")
    for label, workload, variant in (("W1", "W1", "uniform/clustered"),
                                     ("W2", "W2", "grid-fp64/study/clustered")):
        cpu = find(workload, variant, "eglider-cpu")
        if cpu:
            lines.append(f"- CPU {label}: {fmt(rate(cpu))} traj-steps/s on {cpu.get('threads')} "
                         f"threads = {fmt(cpu.get('traj_steps_per_s_per_thread'))} per thread, "
                         f"{fmt(cpu.get('traj_steps_per_s_per_core'))} per physical core "
                         f"(N = {cpu['n']:,}, {cpu.get('steps_per_traj')} steps)")
    if ec:
        lines.append(f"- CPU engine: {fmt(rate(ec))} traj-steps/s on {ec.get('threads')} threads "
                     f"= {fmt(ec.get('traj_steps_per_s_per_core'))} per physical core")
    for r in done:
        if r.get("backend") == "odeint-thrust" and r.get("variant", "").startswith("check/"):
            lines.append(f"- odeint vs eglider, {r['variant']}: max relative position difference "
                         f"{fmt(r.get('max_rel_pos_diff_vs_eglider'))} (median "
                         f"{fmt(r.get('median_rel_pos_diff_vs_eglider'))}) after "
                         f"{r.get('steps_per_traj')} steps, N = {r['n']:,}")
    lines.append("")

    # The Python peer (bench/peers/jax_ensemble.py), at the largest N both ran.
    peer_pairs = [("RK4", "uniform/clustered", "jax-vmap-rk4"),
                  ("dopri5", "uniform/clustered/dopri5", "jax-diffrax-dopri5")]
    rows = []
    for label, variant, backend in peer_pairs:
        peers = {r["n"]: r for r in done if r.get("backend") == backend
                 and r.get("variant") == variant}
        ours = {r["n"]: r for r in done if r.get("backend") == "eglider-gpu"
                and r.get("workload") == "W1" and r.get("variant") == variant}
        common = sorted(set(peers) & set(ours))
        if not common:
            continue
        n = common[-1]
        ratio = rate(ours[n]) / rate(peers[n]) if rate(peers[n]) else None
        target = 100 if label == "dopri5" else None
        rows.append([f"W1 {label}", n, rate(ours[n]), rate(peers[n]), ratio,
                     ("pass" if ratio and ratio >= target else "FAIL") if target else "-",
                     peers[n].get("jax_device", "?")])
    if rows:
        lines.append("## The JAX peer (vmap'd ensembles, FP64; target >= 100x on the adaptive "
                     "workload)")
        lines.append("")
        lines.append(table(["workload", "N", "eglider traj-steps/s", "JAX traj-steps/s",
                            "eglider/JAX", "100x", "JAX device"], rows))
        lines.append("")

    # Flatness.
    lines.append("## Flatness: throughput at N = 1e7 over N = 1e5 (target within 10%)")
    lines.append("")
    rows = []
    keys = []
    for r in done:
        key = (r["workload"], r["variant"], r["backend"])
        if (key not in keys and r.get("backend") in ("eglider-gpu", "odeint-thrust")
                and not r.get("variant", "").startswith("check/")):
            keys.append(key)
    for workload, variant, backend in keys:
        a = find(workload, variant, backend, 100000)
        b = find(workload, variant, backend, 10000000)
        if not a or not b:
            continue
        ratio = rate(b) / rate(a)
        rows.append([workload, variant, backend, rate(a), rate(b), f"{ratio:.3f}",
                     "pass" if abs(ratio - 1.0) <= 0.10 else "FAIL"])
    lines.append(table(["workload", "variant", "backend", "1e5", "1e7", "ratio", "10%"], rows))
    lines.append("")

    # Size sweep.
    lines.append("## traj-steps/s against N")
    lines.append("")
    sizes = sorted({r["n"] for r in done if r.get("backend") in ("eglider-gpu", "odeint-thrust")})
    rows = []
    for workload, variant, backend in keys:
        rows.append([workload, variant, backend] +
                    [rate(find(workload, variant, backend, n)) for n in sizes])
    lines.append(table(["workload", "variant", "backend"] + [f"{n:.0e}" for n in sizes], rows))
    lines.append("")

    # W3 divergence and W4 output.
    w3 = [r for r in done if r["workload"] == "W3" and r.get("n") == n_ref]
    if w3:
        lines.append(f"## W3 (dopri5, events) at N = {n_ref:,}")
        lines.append("")
        rows = [[r["variant"], r.get("traj_steps_per_s"), r.get("rhs_evals_per_s"),
                 r.get("mean_accepted_steps"), r.get("rejected_steps", 0) / r["n"],
                 pct(r.get("active_lane_fraction")), json.dumps(r.get("outcomes", {})),
                 r.get("duration_s")] for r in w3]
        lines.append(table(["variant", "accepted steps/s", "RHS/s", "mean accepted",
                            "mean rejected", "active lanes", "outcomes", "duration s"], rows))
        lines.append("")
    w4 = [r for r in done if r["workload"] == "W4" and r.get("n") == n_ref]
    if w4:
        bw = first.get("memory_bandwidth_bytes_s")
        base = next((r for r in w4 if r["variant"].endswith("no-output")), None)
        lines.append(f"## W4 (W2(b) with trajectory output) at N = {n_ref:,}")
        lines.append("")
        rows = []
        for r in w4:
            wbps = r.get("trajectory_bytes_per_s")
            rows.append([r["variant"], r.get("traj_steps_per_s"),
                         f"{rate(base) / rate(r):.2f}x" if base and rate(r) else "-", wbps,
                         pct(wbps / bw) if wbps and bw else "-",
                         r.get("device_bytes_per_sample")])
        lines.append(table(["variant", "traj-steps/s", "slowdown", "bytes written/s",
                            "of DRAM bandwidth", "B/sample"], rows))
        lines.append("")

    e1 = [r for r in done if r["workload"] == "E1"]
    if e1:
        lines.append("## The product kernel at each register budget (default campaign through "
                     "GpuEngine, dopri5, one day)")
        lines.append("")
        rows = [[r["variant"].split("default-campaign/", 1)[-1], r["n"], r.get("time_s"),
                 r.get("samples_per_s")] for r in e1]
        lines.append(table(["register budget", "samples", "s (median)", "samples/s"], rows))
        lines.append("")

    # End to end.
    e2e = [r for r in done if r["workload"] == "E2E"]
    if e2e:
        lines.append("## End to end: `eglider run` of the default campaign (target: 1e6 samples "
                     "of one day in under 2 s)")
        lines.append("")
        rows = [[r["backend"], r["n"], r.get("time_s"), r.get("cold_run_s"),
                 r.get("engine_runtime_s_median"), r.get("samples_per_s"),
                 ("pass" if r.get("time_s", 1e9) < 2.0 else "FAIL")
                 if r["backend"].endswith("gpu") and r["n"] == n_ref else "-"] for r in e2e]
        lines.append(table(["backend", "samples", "wall s (median)", "cold run s",
                            "engine runtime_s", "samples/s", "< 2 s"], rows))
        lines.append("")

    sass = [r for r in done if r.get("backend") == "sass-static"]
    if sass:
        lines.append("## Static SASS of the bench kernels (whole kernel, not per step)")
        lines.append("")
        rows = [[r["variant"]] + [r.get(k.lower(), 0) for k in SASS_OPCODES] for r in sass]
        lines.append(table(["kernel"] + list(SASS_OPCODES), rows))
        lines.append("")
        lines.append("LDL/STL are local-memory (stack) accesses; MUFU includes the FP64 rcp/rsqrt "
                     "seeds of divisions and square roots.")
        lines.append("")

    if skipped:
        lines.append("## Skipped")
        lines.append("")
        for r in skipped:
            lines.append(f"- {r.get('workload')} {r.get('variant')} {r.get('backend')} "
                         f"N={r.get('n')}: {r['skipped']}")
        lines.append("")
    print("\n".join(lines))


def main(argv):
    if len(argv) >= 2 and argv[1] == "ncu" and len(argv) == 5:
        ncu_command(argv[2], argv[3], argv[4])
    elif len(argv) >= 2 and argv[1] == "e2e" and len(argv) == 4:
        e2e_command(argv[2], argv[3])
    elif len(argv) == 2 and argv[1] == "sass":
        sass_command(sys.stdin)
    elif len(argv) >= 2 and argv[1] == "summary" and len(argv) == 3:
        summary_command(argv[2])
    else:
        print(__doc__, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
