#!/usr/bin/env python3
"""The Python peer of the benchmark suite: what a JAX user would write for W1 instead of eglider.

    jax_ensemble.py BENCH_JSONL [--sizes 1e4,1e5,1e6] [--budget-s 120] >> BENCH_JSONL

Reads W1's right-hand side (the `peer_problem` of the W1 lines eglider_bench wrote: CW frame,
point-mass gravity, cannonball SRP, uniform Q/M E, all FP64) and its settings (RK4 steps per
trajectory and dt; dopri5 duration, rtol, atol and max step), then times two vmap'd ensembles
on the default JAX device:
  jax-vmap-rk4         fixed-step RK4 in lax.fori_loop, vmap over samples (W1 uniform/clustered)
  jax-diffrax-dopri5   diffrax.diffeqsolve(Dopri5, PIDController(pcoeff 0.3, icoeff 0.4)),
                       vmap over samples (W1 uniform/clustered/dopri5)
Initial states are drawn like eglider_bench's clustered set (normal, 0.5 m and 1e-4 m/s about
the hover point) from numpy's generator: the same distribution, not the same numbers. One JSON
line per (backend, N) in eglider_bench's format: median of the timed runs after one warm-up
run (which also compiles), trajectory steps counted as accepted steps.
"""
import argparse
import json
import statistics
import sys
import time


def read_problem(path):
    rk4 = dopri5 = None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            r = json.loads(line)
            if r.get("workload") != "W1" or r.get("backend") != "eglider-gpu" or "skipped" in r:
                continue
            if r.get("variant") == "uniform/clustered" and "peer_problem" in r:
                if rk4 is None or r["n"] > rk4["n"]:
                    rk4 = r
            if r.get("variant") == "uniform/clustered/dopri5":
                if dopri5 is None or r["n"] > dopri5["n"]:
                    dopri5 = r
    if rk4 is None:
        raise SystemExit(f"{path}: no W1 uniform/clustered line with peer_problem "
                         "(run eglider_bench --only W1 first)")
    return rk4["peer_problem"], rk4, dopri5


def emit(record, base):
    out = {k: base[k] for k in ("card", "git_sha", "date", "host_cpu") if k in base}
    out.update(record)
    print(json.dumps(out), flush=True)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bench_jsonl")
    ap.add_argument("--sizes", default="1e4,1e5,1e6")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--budget-s", type=float, default=120.0,
                    help="stop starting larger sizes once this much time is spent")
    ap.add_argument("--max-run-s", type=float, default=20.0,
                    help="skip a size whose predicted run is longer than this")
    args = ap.parse_args(argv)
    start = time.perf_counter()
    problem, rk4_line, dopri5_line = read_problem(args.bench_jsonl)

    try:
        import jax
        jax.config.update("jax_enable_x64", True)
        import jax.numpy as jnp
        import numpy as np
    except ImportError as e:
        emit({"workload": "W1", "variant": "uniform/clustered", "backend": "jax-vmap-rk4",
              "n": 0, "skipped": f"JAX not importable: {e}"}, rk4_line)
        return 0
    try:
        import diffrax
    except ImportError:
        diffrax = None

    device = str(jax.devices()[0])
    n_rad_s = problem["mean_motion_rad_s"]
    mu = problem["mu_m3_s2"]
    a_srp = jnp.array(problem["srp_acceleration_m_s2"])
    qm_e = problem["charge_to_mass_C_kg"] * jnp.array(problem["e_field_V_m"])

    def rhs(t, y, args=None):
        r, v = y[:3], y[3:]
        r2 = jnp.dot(r, r)
        gravity = -mu / (r2 * jnp.sqrt(r2)) * r
        frame = jnp.array([2 * n_rad_s * v[1] + 3 * n_rad_s**2 * r[0], -2 * n_rad_s * v[0],
                           -n_rad_s**2 * r[2]])
        return jnp.concatenate([v, gravity + a_srp + qm_e + frame])

    def initial_states(n, seed):
        rng = np.random.default_rng(seed)
        r = np.array(problem["initial_position_mean_m"]) + rng.normal(
            0.0, problem["initial_position_sigma_m"], (n, 3))
        v = rng.normal(0.0, problem["initial_velocity_sigma_m_s"], (n, 3))
        return jnp.array(np.hstack([r, v]))

    sizes = [int(float(s)) for s in args.sizes.split(",")]

    def sweep(backend, variant, solve, steps_of, settings):
        seconds_per_sample = None
        for n in sizes:
            base = {"workload": "W1", "variant": variant, "backend": backend, "n": n,
                    "jax_version": jax.__version__, "jax_device": device, **settings}
            if time.perf_counter() - start > args.budget_s:
                emit({**base, "skipped": f"time budget of {args.budget_s} s spent"}, rk4_line)
                continue
            if seconds_per_sample and seconds_per_sample * n > args.max_run_s:
                emit({**base, "skipped": f"predicted {seconds_per_sample * n:.1f} s per run "
                      f"> --max-run-s"}, rk4_line)
                continue
            y0 = initial_states(n, 7)
            try:
                t0 = time.perf_counter()
                out = solve(y0)
                jax.block_until_ready(out)
                warm_s = time.perf_counter() - t0
                times = []
                for _ in range(args.repeats):
                    t0 = time.perf_counter()
                    out = solve(y0)
                    jax.block_until_ready(out)
                    times.append(time.perf_counter() - t0)
            except Exception as e:  # out of memory, an XLA failure: reported, next size
                emit({**base, "skipped": f"error: {type(e).__name__}: {str(e)[:200]}"}, rk4_line)
                break
            t = statistics.median(times)
            seconds_per_sample = t / n
            steps = float(steps_of(out, n))
            emit({**base, "warmup": 1, "repeats": len(times), "time_s": t,
                  "time_s_min": min(times), "time_s_max": max(times), "times_s": times,
                  "first_run_s": warm_s, "traj_steps": steps,
                  "traj_steps_per_s": steps / t if t > 0 else 0.0}, rk4_line)

    # Fixed-step RK4 with W1's steps and dt.
    steps = int(rk4_line["steps_per_traj"])
    dt = float(rk4_line["dt_s"])

    def rk4_one(y):
        def step(i, y):
            t = i * dt
            k1 = rhs(t, y)
            k2 = rhs(t + dt / 2, y + dt / 2 * k1)
            k3 = rhs(t + dt / 2, y + dt / 2 * k2)
            k4 = rhs(t + dt, y + dt * k3)
            return y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        return jax.lax.fori_loop(0, steps, step, y)

    sweep("jax-vmap-rk4", "uniform/clustered", jax.jit(jax.vmap(rk4_one)),
          lambda out, n: n * steps, {"integrator": "rk4", "steps_per_traj": steps, "dt_s": dt})

    if diffrax is None:
        emit({"workload": "W1", "variant": "uniform/clustered/dopri5",
              "backend": "jax-diffrax-dopri5", "n": 0, "skipped": "diffrax not importable"},
             rk4_line)
        return 0
    if dopri5_line is None:
        emit({"workload": "W1", "variant": "uniform/clustered/dopri5",
              "backend": "jax-diffrax-dopri5", "n": 0,
              "skipped": "no eglider W1 dopri5 line to take the settings from"}, rk4_line)
        return 0
    duration = float(dopri5_line["duration_s"])
    rtol, atol = float(dopri5_line["rtol"]), float(dopri5_line["atol"])
    max_step = float(dopri5_line["max_step_s"])
    term = diffrax.ODETerm(rhs)
    controller = diffrax.PIDController(rtol=rtol, atol=atol, pcoeff=0.3, icoeff=0.4,
                                       dtmax=max_step)

    def dopri5_one(y):
        sol = diffrax.diffeqsolve(term, diffrax.Dopri5(), t0=0.0, t1=duration, dt0=10.0, y0=y,
                                  stepsize_controller=controller,
                                  saveat=diffrax.SaveAt(t1=True), max_steps=100000)
        return sol.ys[-1], sol.stats["num_accepted_steps"]

    sweep("jax-diffrax-dopri5", "uniform/clustered/dopri5", jax.jit(jax.vmap(dopri5_one)),
          lambda out, n: float(jnp.sum(out[1])),
          {"integrator": "dopri5", "duration_s": duration, "rtol": rtol, "atol": atol,
           "max_step_s": max_step, "diffrax_version": getattr(diffrax, "__version__", "?"),
           "controller": "PIDController(pcoeff=0.3, icoeff=0.4)"})
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
