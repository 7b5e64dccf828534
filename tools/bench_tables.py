#!/usr/bin/env python3
"""The benchmark tables of docs/benchmarks.md (and docs/fuzzing.md), generated from the committed JSON
in bench/results/.

    tools/bench_tables.py --write    rewrite every table between its markers in docs/benchmarks.md
                                     and docs/fuzzing.md (or the markdown files named)
    tools/bench_tables.py --check    exit 1 (with a diff) when a table differs from the JSON

A table sits between `<!-- bench:NAME -->` and `<!-- /bench -->` in the markdown; NAME is a key
of TABLES below. The JSON is what bench/run-benchmarks.sh writes: Google Benchmark's
--benchmark_out format (aggregates of --benchmark_repetitions; the median is shown) and
bench_graph_latency's --json. CTest runs --check (tests/bench), so a figure in these tables cannot
drift from its measurement.
"""
import argparse
import difflib
import json
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results"
MARKER = re.compile(r"(<!-- bench:(?P<name>[a-z_]+) -->\n)(?P<body>.*?)(<!-- /bench -->)", re.S)


class Missing(Exception):
    pass


def load(name):
    path = RESULTS / f"{name}.json"
    if not path.exists():
        raise Missing(f"{path.relative_to(ROOT)} is missing (bench/run-benchmarks.sh {name})")
    return json.loads(path.read_text())


def base_name(run_name):
    """Google Benchmark's run name without the options it appends (/iterations:N, /real_time)."""
    name = re.sub(r"/(iterations:\d+|real_time|min_time:[0-9.]+)", "", run_name)
    # ->Name("BM_X/640x480")->Args({640, 480}) runs as BM_X/640x480/640/480.
    return re.sub(r"(/(\d+)x(\d+))/\2/\3$", r"\1", name)


def median(results, name):
    """The median aggregate of benchmark `name` (or its single run when there were no repetitions)."""
    single = None
    for b in results["benchmarks"]:
        if base_name(b.get("run_name", b["name"])) != name:
            continue
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") == "median":
            return b
        if b.get("run_type", "iteration") == "iteration" and not b.get("error_occurred"):
            single = b
    if single is None:
        raise Missing(f"{name} is not in {results.get('_file', 'the results')}")
    return single


def fmt(value, digits=3):
    """`digits` significant digits, no exponent for the magnitudes of these tables."""
    if value is None:
        return "–"
    if value == 0:
        return "0"
    from math import floor, log10
    decimals = max(0, digits - 1 - int(floor(log10(abs(value)))))
    return f"{value:.{decimals}f}"


def time_of(results, name, unit):
    """CPU time (real time for UseRealTime benchmarks) of the median, in `unit` (us or ms)."""
    b = median(results, name)
    field = "real_time" if "/real_time" in b.get("run_name", b["name"]) else "cpu_time"
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    return b[field] * scale[b["time_unit"]] / scale[unit]


def context_line(*results):
    parts = []
    for r in results:
        c = r["context"]
        load_avg = ", ".join(f"{x:.2f}" for x in c.get("load_avg", []))
        parts.append(f"`{r['_file']}` {c['date'][:16].replace('T', ' ')}, load average {load_avg}")
    return "Source: " + "; ".join(parts) + "."


def table_micro():
    core, visp, slicer = load("bench_core"), load("bench_visp_moments"), load("bench_slicer")
    est, img = load("bench_estimation"), load("bench_imaging")
    for r, n in ((core, "bench_core"), (visp, "bench_visp_moments"), (slicer, "bench_slicer"),
                 (est, "bench_estimation"), (img, "bench_imaging")):
        r["_file"] = f"bench/results/{n}.json"
    features = time_of(core, "BM_FeaturesAndInteraction/400", "us")
    visp_t = time_of(visp, "BM_VispMomentObject/400", "us")
    us = lambda r, n: fmt(time_of(r, n, "us"))
    ms = lambda r, n: fmt(time_of(r, n, "ms"))
    methods = ["curved_line", "straight_line", "kalman", "quadric"]
    rows = [
        ("`BM_FeaturesAndInteraction/400` (moments to order 3, features, 6×6 L, 400 points with normals)",
         f"**{fmt(features)} µs**"),
        ("`BM_VispMomentObject/400` (ViSP 3.5 `vpMomentObject` DENSE_POLYGON, order 3 only, same contour)",
         f"{fmt(visp_t)} µs ({visp_t / features:.0f}× slower)"),
        ("`BM_PolygonMoments/400`, `BM_ContourValidation/400`, `BM_ControlLaw6x6`",
         ", ".join(us(core, n) for n in ("BM_PolygonMoments/400", "BM_ContourValidation/400", "BM_ControlLaw6x6")) + " µs"),
        ("`BM_SliceEllipsoid/400` (arc-length sampling, exact normals)", us(slicer, "BM_SliceEllipsoid/400") + " µs"),
        ("`BM_EstimatorUpdate/<method>/400`: curved line, straight line, Kalman, quadric",
         ", ".join(us(est, f"BM_EstimatorUpdate/{m}/400") for m in methods) + " µs"),
        ("`BM_ModelFreePipeline/curved_line/400` (resampling + update + guard + normal repair, one frame)",
         us(est, "BM_ModelFreePipeline/curved_line/400") + " µs"),
        ("`BM_TwoSectionFrame/curved_line/2x400` (two sections of 400 points, model-free: both estimators, 2 × S5 features, 10 × 6 L, the law; issue #13's budget 2 ms)",
         us(est, "BM_TwoSectionFrame/curved_line/2x400") + " µs"),
        ("`BM_RenderBMode/640x480`, with frame noise",
         ms(img, "BM_RenderBMode/640x480") + ", " + ms(img, "BM_RenderBModeFrameNoise/640x480") + " ms"),
        ("`BM_SnakeTrack/640x480`, `BM_SegmentBinary/640x480`, `BM_ResliceVolume/640x480`",
         ", ".join(ms(img, n) for n in ("BM_SnakeTrack/640x480", "BM_SegmentBinary/640x480", "BM_ResliceVolume/640x480")) + " ms"),
        ("`BM_RenderBinary/640x480`, `BM_RenderBinaryEdgeRamp/640x480` (3 px ramps, the graph's probe for exact-contour scenarios)",
         ms(img, "BM_RenderBinary/640x480") + ", " + ms(img, "BM_RenderBinaryEdgeRamp/640x480") + " ms"),
    ]
    lines = ["| benchmark | median CPU time |", "|---|---|"] + [f"| {a} | {b} |" for a, b in rows]
    return "\n".join(lines) + "\n\n" + context_line(core, visp, slicer, est, img) + "\n"


VENDORS = {0: "Fast", 1: "Cyclone"}


def table_dds():
    dds = load("bench_dds_transport")
    dds["_file"] = "bench/results/bench_dds_transport.json"
    pairs = [(0, 0), (1, 1), (0, 1), (1, 0)]
    header = "| one-way latency, p50 / p99 µs | " + " | ".join(f"{VENDORS[a]}→{VENDORS[b]}" for a, b in pairs) + " |"
    lines = [header, "|---|" + "---|" * len(pairs)]

    def cell(name):
        b = median(dds, name)
        return f"{fmt(b['p50_us'])} / {fmt(b['p99_us'])}"

    for payload, label in (("Twist", "TwistStamped"), ("Image", "640×480 mono8 image")):
        lines.append(f"| {label}, two processes (ping-pong, RTT/2) | " +
                     " | ".join(cell(f"BM_CrossProcessRoundTrip<{payload}>/{a}/{b}") for a, b in pairs) + " |")
        lines.append(f"| {label}, two participants in one process | " +
                     " | ".join(cell(f"BM_DdsOneWay<{payload}>/{a}/{b}") for a, b in pairs) + " |")
    hop = lambda c, v: median(dds, f"BM_ComponentHop/{c}/{v}")
    def pv(b):  # a single repetition when the others failed (error_occurred): say so
        partial = "" if b.get("run_type") == "aggregate" else f" (1 of {b.get('repetitions', 1)} repetitions)"
        return f"{fmt(b['p50_us'])} / {fmt(b['p99_us'])}{partial}"
    lines.append("")
    lines.append("640×480 image from one component to another (p50 / p99 µs): in one container (shared pointer, no "
                 f"serialisation) Fast {pv(hop(1, 0))}, Cyclone {pv(hop(1, 1))}; two containers of one process over DDS "
                 f"Fast {pv(hop(0, 0))}, Cyclone {pv(hop(0, 1))}.")
    return "\n".join(lines) + "\n\n" + context_line(dds) + "\n"


def graph_results():
    g = load("bench_graph_latency")
    return g, [r for r in g["runs"] if r["rate"] == 500], [r for r in g["runs"] if r["rate"] == 1000]


def table_graph_latency():
    g, runs, _ = graph_results()
    lines = ["| graph | timed frames | p50 ms | p99 ms | max ms | p50 after the stamp: image out / normals / servo command |",
             "|---|---|---|---|---|---|"]
    for r in runs:
        s = r["stages"]
        lines.append(f"| {r['label']} | {r['matched']} | {fmt(r['p50_ms'])} | {fmt(r['p99_ms'])} | {fmt(r['max_ms'])} | "
                     f"{fmt(s['imaged']['p50_ms'])} / {fmt(s['estimated']['p50_ms'])} / {fmt(s['servoed']['p50_ms'])} |")
    return "\n".join(lines) + "\n\n" + graph_source(g) + "\n"


def graph_source(g):
    return (f"Source: `bench/results/bench_graph_latency.json` ({g['frames']} images per graph, "
            f"ended {g['date'][:16].replace('T', ' ')} UTC, load average at the end {g['loadavg_at_end']}).")


def table_graph_raw():
    g, _, _ = graph_results()
    pairs = [("fast", "fast"), ("cyclone", "cyclone"), ("fast", "cyclone"), ("cyclone", "fast")]
    name = {"fast": "Fast", "cyclone": "Cyclone"}
    lines = ["| payload, one-way p50 / p99 ms | " + " | ".join(f"{name[a]}→{name[b]}" for a, b in pairs) + " |",
             "|---|" + "---|" * len(pairs)]
    for payload, label in (("image", "image 640×480"), ("normals", "normal field (400 points)"), ("twist", "twist")):
        cells = []
        for a, b in pairs:
            hop = next(h for h in g["raw"] if h["payload"] == payload and h["from"] == a and h["to"] == b)
            cells.append(f"{fmt(hop['one_way']['p50_ms'])} / {fmt(hop['one_way']['p99_ms'])}")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def table_graph_target():
    g, _, _ = graph_results()
    lines = ["| graph | p99 ms | raw hops p99 + one-process p99 + 2 ms | ratio p99 / (raw + one-process) | verdict |",
             "|---|---|---|---|---|"]
    for v in g["verdicts"]:
        ratio = v["p99_ms"] / (v["raw_p99_ms"] + v["in_process_p99_ms"])
        verdict = "within" if v["p99_ms"] <= v["target_ms"] else "**over**"
        lines.append(f"| {v['label']} | {fmt(v['p99_ms'])} | {fmt(v['target_ms'])} | {ratio:.2f} | {verdict} |")
    return "\n".join(lines) + "\n"


def table_graph_streams():
    g, slow, fast = graph_results()
    lines = ["| graph | command rate | received Hz | σ of the period ms | p99 \\|period − T\\| ms | max \\|period − T\\| ms |",
             "|---|---|---|---|---|---|"]
    for r in slow + fast:
        if r["stream_hz"] is None:
            continue
        lines.append(f"| {r['label']} | {r['rate']:.0f} Hz | {r['stream_hz']:.1f} | {fmt(r['jitter_sd_ms'])} | "
                     f"{fmt(r['jitter_p99_dev_ms'])} | {fmt(r['jitter_max_dev_ms'])} |")
    return "\n".join(lines) + "\n"


def table_force_loop():
    f = load("bench_force_loop")
    lines = ["| robot rate | periods | lost | mean period ms | σ of the period ms | p99 \\|period − T\\| ms | max \\|period − T\\| ms | force RMS error N |",
             "|---|---|---|---|---|---|---|---|"]
    for r in f["runs"]:
        lines.append(f"| {r['rate_hz']:.0f} Hz | {group(r['periods'])} | {r['lost']} | {fmt(r['mean_period_ms'], 4)} | "
                     f"{fmt(r['period_sd_ms'])} | {fmt(r['p99_deviation_ms'])} | {fmt(r['max_deviation_ms'])} | "
                     f"{fmt(r['force_rms_error_n'])} |")
    return ("\n".join(lines) + f"\n\nSource: `bench/results/bench_force_loop.json` ({f['vendor']}, {f['seconds']:g} s per rate, "
            f"ended {f['date']}, load average at the end {f['loadavg_at_end']}).\n")


def table_record_soak():
    f = load("bench_record_soak")
    lines = ["| stream | rate | published | recorded | missing |", "|---|---:|---:|---:|---:|"]
    for r in f["streams"]:
        lines.append(f"| `{r['topic']}` | {r['rate_hz']:g} Hz | {group(r['published'])} | {group(r['recorded'])} | "
                     f"{r['published'] - r['recorded']} |")
    return ("\n".join(lines) + f"\n\nSource: `bench/results/bench_record_soak.json` ({f['seconds']:g} s, file "
            f"{f['file_mb']:.0f} MB, {'complete' if f['file_complete'] else 'INCOMPLETE'}; {f['missing']} messages missing in all; "
            f"ended {f['date']}, load average at the end {f['loadavg_at_end']}).\n")


def table_campaigns():
    """One row per recorded campaign (bench/run-campaigns.sh: bench/results/campaigns/<name>.json)."""
    records = sorted((RESULTS / "campaigns").glob("*.json"))
    if not records:
        raise Missing("bench/results/campaigns/ holds no record (bench/run-campaigns.sh)")
    lines = ["| campaign | scenario | runs | successes | success rate (95 % interval) | converged in features | failures |",
             "|---|---|---:|---:|---|---:|---|"]
    for path in records:
        r = json.loads(path.read_text())
        failures = ", ".join(f"{k or 'none'} {n}" for k, n in sorted(r["failures"].items())) or "–"
        low, high = r["success_rate_95ci"]
        lines.append(f"| `{path.stem}` | `{pathlib.Path(r['scenario']).name}` | {r['runs']} | {r['successes']} | "
                     f"{100 * r['success_rate']:.0f} % ({100 * low:.0f}–{100 * high:.0f} %) | {r['converged_in_features']} | "
                     f"{failures} |")
    return "\n".join(lines) + "\n\nSource: `bench/results/campaigns/*.json` (`bench/run-campaigns.sh`; the runs in the `.csv` beside each).\n"


def table_fold_study():
    """Per normals source and remedy of the six-feature folds, the outcomes over the random unions
    (bench/run-fold-study.sh: bench/results/fold_study/<variant>_seed<S>.json)."""
    records = sorted((RESULTS / "fold_study").glob("*.json"))
    if not records:
        raise Missing("bench/results/fold_study/ holds no record (bench/run-fold-study.sh)")
    variants = {}
    for path in records:
        r = json.loads(path.read_text())
        for method, outcomes in r["outcomes"].items():
            v = variants.setdefault((method, r["features"], r["interaction"]), {"cases": 0, "seeds": [], "outcomes": {}})
            v["cases"] += r["cases"]
            v["seeds"].append(r["seed"])
            for label, n in outcomes.items():
                v["outcomes"][label] = v["outcomes"].get(label, 0) + n
    lines = ["| normals | features | interaction | cases (seeds) | at the target pose | another pose, same features | "
             "no progress, slow or other fault |", "|---|---|---|---:|---:|---:|---:|"]
    for (method, features, interaction), v in sorted(variants.items(),
                                                     key=lambda kv: (kv[0][0] != "model", kv[1]["outcomes"].get("ok", 0))):
        o, n = v["outcomes"], v["cases"]
        ok, wrong = o.get("ok", 0), o.get("wrong_pose", 0)
        names = ", ".join(name.strip() for name in features.split(","))
        lines.append(f"| {method} | {names} | {interaction} | {n} ({', '.join(map(str, sorted(v['seeds'])))}) | "
                     f"{ok} ({100 * ok / n:.0f} %) | {wrong} | {n - ok - wrong} |")
    return ("\n".join(lines) + "\n\nSource: `bench/results/fold_study/*.json` (`bench/run-fold-study.sh`, "
            "`model_free_union_batch`).\n")


def group(n):
    """1234567 -> '1 234 567' (the docs' thousands separator)."""
    return f"{n:,}".replace(",", " ")


def table_fuzz():
    """One row per fuzz target (fuzz/fuzz_<target>.cpp), from bench/results/fuzz/<target>.json
    (bench/fuzz/run-fuzz-campaign.sh); a target without a record is listed as not run."""
    targets = [f.stem[len("fuzz_"):] for f in (ROOT / "fuzz").glob("fuzz_*.cpp")]
    lines = ["| target | executions | exec/s | seconds | peak RSS (MB) | crashes | status | run (UTC), commit |",
             "|---|---:|---:|---:|---:|---:|---|---|"]
    total, reached = 0, 0
    for t in sorted(targets):
        path = RESULTS / "fuzz" / f"{t}.json"
        if not path.exists():
            lines.append(f"| `fuzz_{t}` | – | – | – | – | – | not run yet | |")
            continue
        r = json.loads(path.read_text())
        total += r["executions"]
        reached += r["executions"] >= r["runs_requested"] and r["status"] == "ok"
        lines.append(f"| `fuzz_{t}` | {group(r['executions'])} | {group(r['exec_per_s'])} | {r['seconds']:.0f} | "
                     f"{r['peak_rss_mb']} | {r['crashes']} | {r['status']} | {r['started'][:16].replace('T', ' ')}, {r['commit']} |")
    summary = (f"{reached} of {len(targets)} targets ran their 10 M executions to the end with no crash, leak or "
               f"timeout (status ok); {group(total)} executions in all.")
    return "\n".join(lines) + "\n\n" + summary + "\n"


TABLES = {
    "micro": table_micro,
    "dds": table_dds,
    "graph_latency": table_graph_latency,
    "graph_raw": table_graph_raw,
    "graph_target": table_graph_target,
    "graph_streams": table_graph_streams,
    "force_loop": table_force_loop,
    "record_soak": table_record_soak,
    "campaigns": table_campaigns,
    "fold_study": table_fold_study,
    "fuzz": table_fuzz,
}


def regenerate(text):
    """The markdown with every marked table regenerated; raises Missing / KeyError on bad input."""
    def replace(m):
        name = m.group("name")
        if name not in TABLES:
            raise KeyError(f"unknown table <!-- bench:{name} --> (known: {', '.join(TABLES)})")
        return m.group(1) + TABLES[name]() + m.group(4)
    return MARKER.sub(replace, text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true", help="rewrite the tables in the markdown files")
    mode.add_argument("--check", action="store_true", help="fail when a table differs from the JSON")
    parser.add_argument("files", nargs="*", default=["docs/benchmarks.md", "docs/fuzzing.md", "docs/recording.md", "docs/results.md"], help="markdown files (relative to the top)")
    args = parser.parse_args()
    status = 0
    for f in args.files:
        path = ROOT / f
        text = path.read_text()
        found = [m.group("name") for m in MARKER.finditer(text)]
        if not found:
            print(f"{f}: no <!-- bench:NAME --> markers", file=sys.stderr)
            status = 1
            continue
        try:
            new = regenerate(text)
        except (Missing, KeyError) as e:
            print(f"{f}: {e}", file=sys.stderr)
            status = 1
            continue
        if args.write:
            if new != text:
                path.write_text(new)
            print(f"{f}: {len(found)} tables ({', '.join(found)}) regenerated")
        elif new != text:
            sys.stdout.writelines(difflib.unified_diff(text.splitlines(True), new.splitlines(True),
                                                       f"{f} (committed)", f"{f} (from bench/results)"))
            print(f"{f}: tables differ from bench/results: run tools/bench_tables.py --write", file=sys.stderr)
            status = 1
        else:
            print(f"{f}: {len(found)} tables match bench/results")
    return status


if __name__ == "__main__":
    sys.exit(main())
