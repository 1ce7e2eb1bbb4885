"""Every benchmark in one run: `python -m benchmarks [--quick] [--repeat N]`; the last line is one JSON object.

The figures are medians of `--repeat` runs (the 10,000-seam compile: `--large-repeat`, default 1, as one run
takes minutes). Compiles and whole DXF loads run in child processes; a compile's peak RSS is the child's own
(VmHWM, which starts afresh at exec).
Keys (null for a measure left out with --skip): dxf_mb_per_s and dxf_ratio_to_line_split (read_dxf
repeated in this process, against the bare line split), dxf_read_s and dxf_load_s (read_dxf alone, and
read_dxf then every primitive built, both timed in the same fresh child processes),
ik_poses_per_s (all 8 branches, one core, per CPU second), plan_seams_per_s (1,000 seams, collision on),
compile_s and peak_rss_mb ({"10", "100", "1000", "10000"}: the generated part, DXF -> RAPID, collision on;
null for a size not run, as in --quick), batch_speedup_2_jobs (`batch --jobs 1` time / `--jobs 2` time),
batch_two_process_ceiling (`batch --jobs 1` time / the time of its two halves run as two independent
`--jobs 1` batches at once: what two cores of this machine give without any pool), near_seam_s
(compiler.collision.bodies.near_seam on 10^6 path samples, CPU s; bench_near_seam.py), step_load_s (a 20-part STEP
assembly loaded with --detect-seams, median wall s; bench_step.py; null without the `step` extra), machine.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
HERE = Path(__file__).resolve().parent
# this checkout's packages, the benchmark scripts as modules, and the tests' DXF writer
for entry in (str(HERE), str(REPO / "tests"), str(REPO)):
    if entry not in sys.path:
        sys.path.insert(0, entry)

COMPILE_SIZES = ("10", "100", "1000", "10000")


@dataclass(frozen=True)
class Config:
    repeat: int = 3
    large_repeat: int = 1  # runs of the 10,000-seam compile
    dxf_mb: float = 50.0
    ik_poses: int = 100_000
    plan_seams: int = 1000
    compile_seams: tuple = (10, 100, 1000, 10000)
    batch_drawings: int = 20  # as the catalogue of the batch tests (issue 14: 20 drawings)
    batch_seams: int = 100
    near_seam_samples: int = 1_000_000


FULL = Config()
QUICK = Config(repeat=1, dxf_mb=2.0, ik_poses=20_000, plan_seams=20, compile_seams=(10, 100), batch_drawings=2,
               batch_seams=5, near_seam_samples=100_000)


def log(text: str) -> None:
    print(text, flush=True)


def child(argv: list[str], env_cwd: Path = REPO) -> tuple[float, float, str]:
    """Run `python argv...` to its end: (wall s, peak RSS in MB as its rusage says, stdout). That
    figure starts at this process's RSS when it forks (Linux keeps ru_maxrss across fork and exec),
    so a child that knows better says its own peak (`own_peak_rss_mb`)."""
    start = time.perf_counter()
    proc = subprocess.Popen([sys.executable, *argv], stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=env_cwd,
                            text=True)
    out, err = proc.stdout.read(), proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.perf_counter() - start
    if proc.returncode not in (0,):
        raise RuntimeError(f"{' '.join(argv)} exited {proc.returncode}: {err.strip()[-500:]}")
    return wall, usage.ru_maxrss / 1024.0, out  # ru_maxrss is in KiB on Linux


def bench_dxf(config: Config, tmp: Path) -> dict:
    import bench_dxf

    path = tmp / "bench.dxf"
    bench_dxf.generate_file(path, config.dxf_mb)
    m = bench_dxf.measure(path, config.repeat)
    path.unlink()
    log(f"dxf: {m['size_mb']:.1f} MB, read_dxf {m['read_s']:.2f} s ({m['size_mb'] / m['read_s']:.1f} MB/s, "
        f"{m['read_s'] / m['bare_s']:.2f}x the bare split); in fresh processes: read_dxf {m['cold_read_s']:.2f} s, "
        f"whole load {m['load_s']:.2f} s ({m['load_s'] / m['cold_read_s']:.2f}x read_dxf)")
    return {"dxf_mb_per_s": m["size_mb"] / m["read_s"], "dxf_ratio_to_line_split": m["read_s"] / m["bare_s"],
            "dxf_read_s": m["cold_read_s"], "dxf_load_s": m["load_s"]}


def bench_ik(config: Config) -> dict:
    import bench_ik
    from compiler.robot.description import get_robot

    robot = get_robot("irb1400")
    _, poses = bench_ik.random_poses(robot, config.ik_poses)
    _, cpu, _ = bench_ik.closed_form(robot, poses, max(config.repeat, 3))
    log(f"ik: {config.ik_poses / cpu:,.0f} poses/s (all 8 branches, one core, CPU time)")
    return {"ik_poses_per_s": config.ik_poses / cpu}


def bench_plan(config: Config) -> dict:
    import bench_plan

    wall, _ = bench_plan.plan_time(config.plan_seams, config.repeat, collision=True)
    log(f"plan: {config.plan_seams} seams in {wall:.2f} s, collision on ({config.plan_seams / wall:.0f} seams/s)")
    return {"plan_seams_per_s": config.plan_seams / wall}


def bench_compile(config: Config, tmp: Path) -> dict:
    import bench_plan

    seconds = {key: None for key in COMPILE_SIZES}
    rss = {key: None for key in COMPILE_SIZES}
    for seams in config.compile_seams:
        drawing = tmp / f"part_{seams}.dxf"
        bench_plan.generated_drawing(seams).write(drawing)
        runs = []
        for _ in range(config.large_repeat if seams >= 10000 else config.repeat):
            _, _, out = child(["-m", "benchmarks", "--compile-child", str(drawing), str(tmp / f"out_{seams}")])
            said = json.loads(out.splitlines()[-1])
            runs.append((said["compile_s"], said["peak_rss_mb"]))
        seconds[str(seams)] = statistics.median(r[0] for r in runs)
        rss[str(seams)] = statistics.median(r[1] for r in runs)
        log(f"compile: {seams} seams -> RAPID, collision on: {seconds[str(seams)]:.2f} s, peak RSS "
            f"{rss[str(seams)]:.0f} MB (median of {len(runs)})")
    return {"compile_s": seconds, "peak_rss_mb": rss}


def compile_child(drawing: str, out_dir: str) -> None:
    """In the child: the whole compile of one drawing (read, plan with collision, emit RAPID, write)."""
    from cad2robot.api import compile

    start = time.perf_counter()
    compile(drawing, robot="irb1400", target="rapid", out_dir=out_dir)
    print(json.dumps({"compile_s": time.perf_counter() - start, "peak_rss_mb": own_peak_rss_mb()}))


def own_peak_rss_mb() -> float:
    """This process's peak resident memory since its exec (VmHWM of /proc/self/status: the memory
    map is new at exec, while ru_maxrss keeps the forking parent's)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0  # kB
    except OSError:
        pass
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # an upper bound where /proc is absent


def bench_batch(config: Config, tmp: Path) -> dict:
    import bench_plan

    inputs = []
    for k in range(config.batch_drawings):
        path = tmp / f"batch_{k}.dxf"
        bench_plan.generated_drawing(config.batch_seams, seed=100 + k).write(path)
        inputs.append(str(path))
    times = {1: [], 2: [], "halves": []}
    half = len(inputs) // 2
    for _ in range(config.repeat):
        for jobs in (1, 2):  # alternate, so both see the same machine load
            wall, _, _ = child(["-m", "cad2robot", "batch", *inputs, "--robot", "irb1400", "-o",
                                str(tmp / f"batch_out_{jobs}"), "--jobs", str(jobs)])
            times[jobs].append(wall)
        if half:  # the machine's own ceiling: the two halves as two independent one-process batches at once
            times["halves"].append(_two_at_once([
                ["-m", "cad2robot", "batch", *part, "--robot", "irb1400", "-o", str(tmp / f"batch_half_{k}"),
                 "--jobs", "1"] for k, part in enumerate((inputs[:half], inputs[half:]))]))
    one, two = statistics.median(times[1]), statistics.median(times[2])
    ceiling = one / statistics.median(times["halves"]) if times["halves"] else None
    log(f"batch: {config.batch_drawings} drawings of {config.batch_seams} seams: --jobs 1 {one:.2f} s, "
        f"--jobs 2 {two:.2f} s ({one / two:.2f}x); two independent --jobs 1 halves at once: "
        + ("-" if ceiling is None else f"{one / ceiling:.2f} s ({ceiling:.2f}x, what 2 cores give with no pool)"))
    return {"batch_speedup_2_jobs": one / two, "batch_two_process_ceiling": ceiling}


def _two_at_once(argvs: list[list[str]]) -> float:
    """Wall time until both `python argv...` have ended, started together."""
    start = time.perf_counter()
    procs = [subprocess.Popen([sys.executable, *argv], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=REPO)
             for argv in argvs]
    for proc, argv in zip(procs, argvs):
        err = proc.communicate()[1]
        if proc.returncode != 0:
            raise RuntimeError(f"{' '.join(argv)} exited {proc.returncode}: {err.decode(errors='replace')[-500:]}")
    return time.perf_counter() - start


def bench_near_seam(config: Config) -> dict:
    import bench_near_seam

    seconds = bench_near_seam.measure(config.near_seam_samples, config.repeat)
    log(f"near_seam: {config.near_seam_samples} samples in {seconds:.3f} s CPU (median of {config.repeat})")
    return {"near_seam_s": seconds}


def bench_step(config: Config) -> dict:
    import importlib.util

    if importlib.util.find_spec("OCP") is None:
        log("step: left out, the `step` extra (OCP) is not installed")
        return {"step_load_s": None}
    import bench_step

    seconds, seams, _ = bench_step.measure(config.repeat)
    log(f"step: 20-part STEP assembly with --detect-seams in {seconds:.2f} s ({seams} seams, median of {config.repeat})")
    return {"step_load_s": seconds}


def machine() -> dict:
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else None
    return {"cpus": cpus, "load_1min_at_start": load, "python": platform.python_version(),
            "platform": platform.platform(), "processor": platform.processor() or platform.machine()}


# measure -> the keys it gives (null when skipped)
MEASURES = {
    "dxf": ("dxf_mb_per_s", "dxf_ratio_to_line_split", "dxf_read_s", "dxf_load_s"),
    "ik": ("ik_poses_per_s",),
    "plan": ("plan_seams_per_s",),
    "compile": ("compile_s", "peak_rss_mb"),
    "batch": ("batch_speedup_2_jobs", "batch_two_process_ceiling"),
    "near_seam": ("near_seam_s",),
    "step": ("step_load_s",),
}


def run(config: Config, skip=()) -> dict:
    result = {"machine": machine(), "config": asdict(config), "skipped": sorted(skip)}
    with tempfile.TemporaryDirectory(prefix="cad2robot-bench-") as tmp:
        tmp = Path(tmp)
        measures = {"dxf": lambda: bench_dxf(config, tmp), "ik": lambda: bench_ik(config),
                    "plan": lambda: bench_plan(config), "compile": lambda: bench_compile(config, tmp),
                    "batch": lambda: bench_batch(config, tmp), "near_seam": lambda: bench_near_seam(config),
                    "step": lambda: bench_step(config)}
        for name, measure in measures.items():
            if name in skip:
                result.update(dict.fromkeys(MEASURES[name]))
                if name == "compile":
                    result.update({key: dict.fromkeys(COMPILE_SIZES) for key in MEASURES[name]})
            else:
                result.update(measure())
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes, one run each (a CI-sized check)")
    parser.add_argument("--repeat", type=int, help="runs per figure (default 3, --quick 1)")
    parser.add_argument("--large-repeat", type=int, help="runs of the 10,000-seam compile (default 1)")
    parser.add_argument("--compile-seams", help="comma-separated sizes of the compile benchmark (of 10,100,1000,10000)")
    parser.add_argument("--skip", default="", help=f"comma-separated measures to leave out (of {','.join(MEASURES)})")
    args = parser.parse_args(argv)
    skip = {name for name in args.skip.split(",") if name}
    if skip - set(MEASURES):
        parser.error(f"--skip: choose among {','.join(MEASURES)}")
    config = QUICK if args.quick else FULL
    if args.repeat:
        config = replace(config, repeat=args.repeat)
    if args.large_repeat:
        config = replace(config, large_repeat=args.large_repeat)
    if args.compile_seams:
        sizes = tuple(int(s) for s in args.compile_seams.split(","))
        if any(str(s) not in COMPILE_SIZES for s in sizes):
            parser.error(f"--compile-seams: choose among {','.join(COMPILE_SIZES)}")
        config = replace(config, compile_seams=sizes)
    result = run(config, skip)
    print(json.dumps(result, sort_keys=True))
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--compile-child":
        compile_child(sys.argv[2], sys.argv[3])
        raise SystemExit(0)
    raise SystemExit(main())
