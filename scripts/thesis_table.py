#!/usr/bin/python3
"""Generates scenarios/thesis/README.md from the manifest and each run's summary.json.

    thesis_table.py [--manifest scenarios/thesis/manifest.yaml] [--out scenarios/thesis/README.md]

The whole README is generated (the discussion and the list of choices come from the manifest's
`discussion:` and `assumptions:` fields), so the manifest stays the single source: edit it and
rerun, never the README. For every figure panel / table row it puts the thesis's words and
iterations / CPU seconds beside iceplan's Ipopt status, iterations, wall time, the minimum node
distance to each target with "overflown" (within the manifest's overflight_radius_m, 5 m) and
the RK4 deviation, and marks the rows whose result differs in kind from the thesis: a target
the thesis overflew that iceplan misses or the reverse (the manifest's thesis_overflown /
thesis_overflown_count), an acceptable-vs-optimal stop, or a failed solve. Runs not solved yet
are listed as such. Never solves.

Exit status: 0 written; 2 a bad manifest, scenario file or output directory (the README is
still written, with the problem in the row; every problem is printed).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures  # noqa: E402  (same directory: output-dir reading and manifest helpers)

SOLVED_STATUSES = {"Solve_Succeeded", "Solved_To_Acceptable_Level"}


def md(text):
    """One table cell: no newlines, pipes escaped."""
    return " ".join(str(text).split()).replace("|", "\\|")


def fmt_num(x, digits=3):
    """iceplan's numbers: 3 significant digits (whole numbers from 1000 up)."""
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.{digits}g}" if abs(x) < 10 ** digits else f"{x:.0f}"
    return str(x)


def fmt_thesis(x):
    """The thesis's numbers as it prints them (0.733, 1.325, 4.103)."""
    if x is None:
        return "-"
    return f"{x:.3f}" if isinstance(x, float) and x != int(x) else f"{x:g}"


def yes_no(b):
    return "yes" if b else "no"


class Result:
    """What one entry's output directory says (or why there is nothing)."""

    def __init__(self, entry, roots, radius):
        self.error = None
        self.summary = None
        self.scenario_path = None
        self.out_dir = None
        self.output = None
        self.min_dist = {}  # name -> metres
        self.rk4 = None
        try:
            self.scenario_path, self.output = figures.scenario_output(entry, roots)
            self.out_dir = figures.resolve(self.output, roots)
            if os.path.isdir(self.out_dir):
                od = figures.OutputDir(os.path.relpath(self.out_dir))
                self.summary = od.summary()
                for t in self.summary["targets"]:
                    d = t.get("min_distance_m")
                    self.min_dist[str(t["name"])] = float(d) if figures._is_number(d) else None
                if any(v is None for v in self.min_dist.values()):  # not in the summary: compute
                    for name, d in figures.target_distances(od).items():
                        if self.min_dist.get(name) is None:
                            self.min_dist[name] = float(d.min())
                self.rk4 = self.summary.get("rk4_max_position_deviation_m")
        except figures.InputError as exc:
            self.error = str(exc)
            self.summary = None
        self.radius = radius

    @property
    def ran(self):
        return self.summary is not None

    def overflown(self, name):
        d = self.min_dist.get(name)
        return d is not None and d <= self.radius


def differences(entry, res):
    """Reasons the iceplan result differs in kind from the thesis's ([] when none)."""
    if not res.ran:
        return []
    out = []
    s = res.summary
    status = str(s.get("status", "?"))
    solved = s.get("solved")
    if solved is False or (solved is None and status not in SOLVED_STATUSES):
        out.append(f"iceplan did not solve ({status})")
    want = entry.get("thesis_solution")
    if want == "acceptable" and status == "Solve_Succeeded":
        out.append("thesis stopped at an acceptable point, iceplan found an optimal one")
    elif want == "optimal" and status == "Solved_To_Acceptable_Level":
        out.append("thesis found an optimal point, iceplan stopped at an acceptable one")
    for name, thesis_yes in (entry.get("thesis_overflown") or {}).items():
        if name not in res.min_dist:
            out.append(f"manifest target {name} is not in summary.json")
            continue
        d = res.min_dist[name]
        if thesis_yes and not res.overflown(name):
            out.append(f"thesis overflew {name}, iceplan misses it ({d:.1f} m)")
        elif not thesis_yes and res.overflown(name):
            out.append(f"thesis did not overfly {name}, iceplan does ({d:.1f} m)")
    count = entry.get("thesis_overflown_count")
    if count is not None:
        got = sum(1 for n in res.min_dist if res.overflown(n))
        if got != count:
            out.append(f"thesis overflew {count} target(s), iceplan {got}")
    return out


def target_cell(entry, res):
    if not res.ran:
        return "-"
    thesis = entry.get("thesis_overflown") or {}
    parts = []
    for name, d in res.min_dist.items():
        text = f"{name}: {d:.1f} m, {yes_no(res.overflown(name))}"
        if name in thesis:
            text += f" (thesis {yes_no(thesis[name])})"
            if bool(thesis[name]) != res.overflown(name):
                text = f"**{text}**"
        parts.append(text)
    return "<br>".join(parts)


def build(manifest_path, readme_path):
    manifest = figures.load_manifest(manifest_path)
    roots = [os.getcwd(), figures.repo_root_of(manifest_path)]
    radius = float(manifest.get("overflight_radius_m", figures.OVERFLIGHT_RADIUS_M))
    readme_dir = os.path.dirname(os.path.abspath(readme_path))
    manifest_rel = os.path.relpath(os.path.abspath(manifest_path), roots[1])
    entries = manifest["entries"]
    results = {e["id"]: Result(e, roots, radius) for e in entries}
    errors = [f"{i}: {r.error}" for i, r in results.items() if r.error]

    L = []
    L.append("<!-- GENERATED by scripts/thesis_table.py from "
             f"{manifest_rel} and each run's summary.json. Do not edit: change the "
             "manifest and regenerate. -->")
    L.append("")
    L.append("# Thesis chapter 4, reproduced with iceplan")
    L.append("")
    L.append("One scenario file per run of the thesis's chapter 4 (offline planning, sections "
             "4.4-4.9 and the IPOPT rows of Table 4.6); where a figure and a table row are the "
             "same run, one file serves both. Parameters follow the reference rows B1-B15 of "
             "FORMULATION.md; the values chosen where the thesis is silent are listed below.")
    L.append("")
    L.append("Reproduce (from the repository root):")
    L.append("")
    L.append("```sh")
    L.append("for f in scenarios/thesis/*.yaml; do")
    L.append('  [ "$(basename "$f")" = manifest.yaml ] || ./build/iceplan solve "$f"')
    L.append("done")
    L.append(f"/usr/bin/python3 scripts/figures.py --manifest {manifest_rel} --out figures/")
    L.append("/usr/bin/python3 scripts/thesis_table.py")
    L.append("```")
    L.append("")
    n_ran = sum(1 for r in results.values() if r.ran)
    diffs = {e["id"]: differences(e, results[e["id"]]) for e in entries}
    n_diff = sum(1 for d in diffs.values() if d)
    L.append(f"{len(entries)} figure panels and table rows; {n_ran} with an iceplan result; "
             f"{n_diff} differ in kind from the thesis (marked **DIFFERS**). \"Overflown\" = a "
             f"planned node within {radius:g} m of the target. Thesis CPU times are from a 2012 "
             "Core2 Duo under Windows with Ipopt 3.8.1: compare orders of magnitude, and "
             "iteration counts as distributions (FORMULATION.md, \"What to expect\").")
    L.append("")

    L.append("## Results")
    L.append("")
    L.append("| id | scenario | thesis: result | thesis it / CPU s | iceplan status | it | wall ms "
             "| min node distance per target, overflown | RK4 dev. m (thesis / iceplan) "
             "| differs in kind |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for e in entries:
        r = results[e["id"]]
        scen = r.scenario_path or e["scenario"]
        scen_link = f"[{os.path.basename(scen)}]({os.path.relpath(scen, readme_dir)})"
        if e.get("b_row"):
            scen_link += f" ({e['b_row']})"
        thesis_it = f"{fmt_thesis(e.get('thesis_iterations'))} / {fmt_thesis(e.get('thesis_cpu_s'))}"
        if e.get("thesis_solution"):
            thesis_it += f" ({e['thesis_solution']})"
        thesis_rk4 = fmt_thesis(e.get("thesis_rk4_deviation_m"))
        if r.error:
            status, it, wall, targets, rk4 = f"error: {r.error}", "-", "-", "-", "-"
        elif not r.ran:
            status, it, wall, targets, rk4 = "not run", "-", "-", "-", "-"
        else:
            s = r.summary
            status = str(s.get("status", "?"))
            it = fmt_num(s.get("iterations"))
            w = s.get("wall_time_s")
            wall = f"{1000.0 * w:.0f}" if figures._is_number(w) else "-"
            targets = target_cell(e, r)
            rk4 = fmt_num(r.rk4) if figures._is_number(r.rk4) else "-"
        d = diffs[e["id"]]
        differs = ("**DIFFERS**: " + "; ".join(d)) if d else ("no" if r.ran else "-")
        ident = f"**{e['id']}**" if d else e["id"]
        L.append("| " + " | ".join(md(c) for c in [
            ident, scen_link, e.get("thesis_says", ""), thesis_it, status, it, wall, targets,
            f"{thesis_rk4} / {rk4}", differs]) + " |")
    L.append("")

    L.append("## Scenario files")
    L.append("")
    L.append("| file | B row | used by | output | result |")
    L.append("|---|---|---|---|---|")
    by_file = {}
    for e in entries:
        r = results[e["id"]]
        key = r.scenario_path or e["scenario"]
        by_file.setdefault(key, {"b": e.get("b_row"), "ids": [], "res": r})["ids"].append(e["id"])
    for scen, info in by_file.items():
        r = info["res"]
        out = r.output or "?"
        state = "error" if r.error else (str(r.summary.get("status", "?")) if r.ran else "not run")
        L.append("| " + " | ".join(md(c) for c in [
            f"[{os.path.basename(scen)}]({os.path.relpath(scen, readme_dir)})", info["b"] or "-",
            ", ".join(info["ids"]), f"`{out}`", state]) + " |")
    L.append("")

    L.append("## Values chosen where the thesis is silent")
    L.append("")
    for a in manifest.get("assumptions") or []:
        L.append("- " + " ".join(str(a).split()))
    L.append("")
    L.append("## Discussion")
    L.append("")
    L.append(" ".join(str(manifest.get("discussion") or "(none yet)").split()))
    L.append("")

    text = "\n".join(L)
    tmp = readme_path + ".tmp"
    os.makedirs(readme_dir, exist_ok=True)
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, readme_path)
    print(f"wrote {readme_path}: {len(entries)} rows, {n_ran} with results, {n_diff} differ in kind")
    return errors


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    default_manifest = os.path.relpath(os.path.join(here, "..", "scenarios", "thesis", "manifest.yaml"))
    p = argparse.ArgumentParser(description="Generates scenarios/thesis/README.md (never solves).")
    p.add_argument("--manifest", default=default_manifest)
    p.add_argument("--out", help="README path (default: README.md beside the manifest)")
    args = p.parse_args(argv)
    out = args.out or os.path.join(os.path.dirname(args.manifest), "README.md")
    try:
        errors = build(args.manifest, out)
    except figures.InputError as exc:
        errors = [str(exc)]
    for e in errors:
        print(f"error: {e}", file=sys.stderr)
    return 2 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
