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

Online-planning entries (output of `iceplan mpc`: flown.csv, mpc_log.csv, a summary.json with
"command": "mpc") get their own table: steps, failed steps, fallbacks, median / p95 solve
wall time and median iterations (hot start against the cold twin where mpc_log.csv has the
cold_* columns), each target's closest approach (to its true and its last reported position,
and when) and the open-loop flight's end, beside the thesis's numbers (the manifest's
thesis_closest, thesis_open_loop_end_offset_m, thesis_solve_s, thesis_crashed_after_steps,
thesis_overflown).

Exit status: 0 written; 2 a bad manifest, scenario file or output directory (the README is
still written, with the problem in the row; every problem is printed).
"""

import argparse
import math
import os
import sys

import numpy as np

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


def is_mpc_entry(entry):
    """An online-planning entry by its kinds (Result also looks for the scenario's `mpc:`)."""
    return any(str(k).startswith("mpc_") for k in (entry.get("kinds") or []))


class MpcStats:
    """The numbers of one `iceplan mpc` output directory the online table shows."""

    def __init__(self, od):
        s = od.summary()
        log = od.csv("mpc_log.csv")
        self.steps = int(s.get("steps", len(log)))
        self.failed = int(s.get("failures", int((log["fallback"] != "none").sum())))
        fb = s.get("fallbacks")
        self.fallbacks = int(fb.get("total")) if isinstance(fb, dict) and "total" in fb \
            else int((log["fallback"] != "none").sum())
        self.failed_steps = [int(x) for x in log.loc[log["fallback"] != "none", "step"]]
        st = s.get("solve_time_ms") or {}
        self.solve_median = st.get("median")
        self.solve_p95 = st.get("p95")
        self.it_median = s.get("iterations_median")
        warm = log["warm_start"].to_numpy() != 0
        self.warm_steps = int(warm.sum())
        self.cold = None  # (warm median ms, cold median ms, warm median it, cold median it)
        if "cold_iterations" in log.columns:
            has = np.isfinite(log["cold_iterations"].to_numpy()) & warm
            if has.any():
                self.cold = (float(np.median(log["solve_wall_ms"].to_numpy()[has])),
                             float(np.median(log["cold_solve_wall_ms"].to_numpy()[has])),
                             float(np.median(log["iterations"].to_numpy()[has])),
                             float(np.median(log["cold_iterations"].to_numpy()[has])))
        self.first_solves = [(int(r.step), float(r.solve_wall_ms), str(r.status), str(r.fallback))
                             for r in log.sort_values("step").itertuples()]
        # closest approach of the flown path, to the true and to the last reported position
        flown = od.csv("flown.csv")
        t = flown["t_s"].to_numpy()
        n, e = flown["north_m"].to_numpy(), flown["east_m"].to_numpy()
        every = (s.get("mpc") or {}).get("target_update_every_s")
        reports = np.arange(0.0, t[-1] + 1e-9, float(every)) if figures._is_number(every) and every > 0 \
            else np.array([0.0])
        k = np.clip(np.searchsorted(reports, t + 1e-9, side="right") - 1, 0, len(reports) - 1)
        self.closest = {}  # name -> {"true": (m, t), "reported": (m, t)}
        for tg in od.targets():
            name = str(tg["name"])
            tn, te = flown[f"{name}_north_m"].to_numpy(), flown[f"{name}_east_m"].to_numpy()
            d = np.hypot(n - tn, e - te)
            dr = np.hypot(n - np.interp(reports, t, tn)[k], e - np.interp(reports, t, te)[k])
            j, jr = int(np.argmin(d)), int(np.argmin(dr))
            self.closest[name] = {"true": (float(d[j]), float(t[j])),
                                  "reported": (float(dr[jr]), float(t[jr]))}
        self.duration = float(t[-1])
        # the first plan's inputs flown open loop: how far from the plan's own end it ends
        # (open_loop.csv flies step 0's inputs: not a plan's when step 0's solve failed)
        self.open_loop_end = None
        self.open_loop_note = None
        if od.has("open_loop.csv") and od.has("plans.csv"):
            ol, plans = od.csv("open_loop.csv"), od.csv("plans.csv")
            first = plans[plans["plan"] == plans["plan"].min()].sort_values("node")
            if int(first["step"].iloc[0]) != 0:
                self.open_loop_note = "step 0 failed: no first plan flown open loop"
                first = None
        else:
            first = None
        if first is not None:
            dn = float(ol["north_m"].iloc[-1] - first["north_m"].iloc[-1])
            de = float(ol["east_m"].iloc[-1] - first["east_m"].iloc[-1])
            self.open_loop_end = (math.hypot(dn, de), dn, de)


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
        self.mpc = None  # MpcStats of an online-planning run
        self.is_mpc = is_mpc_entry(entry)
        try:
            self.scenario_path, self.output = figures.scenario_output(entry, roots)
            scen = figures.load_yaml(self.scenario_path, f"scenario file of {entry['id']}")
            self.is_mpc = self.is_mpc or (isinstance(scen, dict) and "mpc" in scen)
            self.out_dir = figures.resolve(self.output, roots)
            if os.path.isdir(self.out_dir):
                od = figures.OutputDir(os.path.relpath(self.out_dir))
                self.summary = od.summary()
                if self.summary.get("command") == "mpc" or od.has("flown.csv"):
                    self.is_mpc = True
                if self.is_mpc:
                    self.mpc = MpcStats(od)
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


def mpc_differences(entry, res, tol_m, tol_s, radius):
    """Reasons an online-planning result differs in kind from the thesis's ([] when none)."""
    if not res.ran or res.mpc is None:
        return []
    m, out = res.mpc, []
    for name, want in (entry.get("thesis_closest") or {}).items():
        if name not in m.closest:
            out.append(f"manifest target {name} is not in summary.json")
            continue
        to = str(want.get("to", "true"))
        d, t = m.closest[name]["reported" if to == "reported" else "true"]
        where = "last reported position" if to == "reported" else "true position"
        if abs(d - float(want["m"])) > tol_m:
            out.append(f"closest to {name}'s {where} {d:.1f} m, thesis {float(want['m']):g} m")
        elif abs(t - float(want["t_s"])) > tol_s:
            out.append(f"closest to {name}'s {where} at t = {t:g} s, thesis at {float(want['t_s']):g} s "
                       "(a different pass)")
    for name, thesis_yes in (entry.get("thesis_overflown") or {}).items():
        if name not in m.closest:
            out.append(f"manifest target {name} is not in summary.json")
            continue
        d = m.closest[name]["true"][0]
        if bool(thesis_yes) != (d <= radius):
            out.append(f"thesis {'overflew' if thesis_yes else 'did not overfly'} {name}, "
                       f"iceplan's flown path {'misses it' if thesis_yes else 'does'} ({d:.1f} m)")
    want = entry.get("thesis_open_loop_end_offset_m")
    if want is not None and m.open_loop_end is None and m.open_loop_note:
        out.append(f"no open-loop flight of a first plan to compare ({m.open_loop_note})")
    if want is not None and m.open_loop_end is not None:
        got = m.open_loop_end[0]
        if abs(got - float(want)) > 0.25 * float(want):
            out.append(f"open-loop flight ends {got:.0f} m from the plan's end, thesis {float(want):g} m")
    crashed = entry.get("thesis_crashed_after_steps")
    if crashed is not None:
        how = ("no step failed" if m.failed == 0 else
               f"{m.failed} failed step{'' if m.failed == 1 else 's'}, each flying a fallback")
        out.append(f"the thesis's controller crashed after {crashed} solves; iceplan flies all "
                   f"{m.steps} steps ({how})")
    first = entry.get("thesis_solve_s")
    if first:
        mine = m.first_solves[:len(first)]
        failed = [s for s, _, _, fb in mine if fb != "none"]
        if failed:
            out.append(f"the thesis's first {len(first)} solves all converged and got faster; "
                       f"iceplan's step(s) {', '.join(map(str, failed))} failed "
                       f"({', '.join(sorted({st for s, _, st, fb in mine if fb != 'none'}))})")
    if m.cold is not None and first:
        if m.cold[0] >= m.cold[1]:
            out.append(f"hot start not faster than cold (median {m.cold[0]:.0f} vs {m.cold[1]:.0f} ms)")
    return out


def mpc_thesis_cell(entry):
    parts = []
    for name, w in (entry.get("thesis_closest") or {}).items():
        where = "last report" if str(w.get("to", "true")) == "reported" else "true"
        parts.append(f"{name}: {float(w['m']):g} m at {float(w['t_s']):g} s ({where})")
    for name, yes in (entry.get("thesis_overflown") or {}).items():
        parts.append(f"{name}: {'overflown' if yes else 'not overflown'}")
    if entry.get("thesis_open_loop_end_offset_m") is not None:
        parts.append(f"open loop ends {float(entry['thesis_open_loop_end_offset_m']):g} m from the plan's end")
    if entry.get("thesis_solve_s"):
        parts.append("first solves " + ", ".join(f"{x:g}" for x in entry["thesis_solve_s"]) + " s")
    if entry.get("thesis_crashed_after_steps") is not None:
        parts.append(f"crashed after {entry['thesis_crashed_after_steps']} solves")
    return "<br>".join(parts) if parts else "-"


def mpc_target_cell(res, radius, show_open_loop=False):
    m = res.mpc
    parts = []
    for name, c in m.closest.items():
        (d, t), (dr, tr) = c["true"], c["reported"]
        text = f"{name}: {d:.1f} m at {t:g} s"
        if abs(dr - d) > 0.05 or abs(tr - t) > 0.05:
            text += f" (last report {dr:.1f} m at {tr:g} s)"
        if d <= radius:
            text += ", overflown"
        parts.append(text)
    if m.open_loop_end is not None and (m.open_loop_end[0] > 1.0 or show_open_loop):
        dist, dn, de = m.open_loop_end
        parts.append(f"open loop ends {dist:.0f} m from the plan's end ({dn:+.0f} N, {de:+.0f} E)")
    elif m.open_loop_note and show_open_loop:
        parts.append(m.open_loop_note)
    return "<br>".join(parts)


def mpc_solve_cell(res, n_first):
    m = res.mpc
    med = f"{m.solve_median:.0f}" if figures._is_number(m.solve_median) else "-"
    p95 = f"{m.solve_p95:.0f}" if figures._is_number(m.solve_p95) else "-"
    text = f"{med} / {p95}"
    if m.cold is not None:
        text += f"<br>hot {m.cold[0]:.0f} vs cold {m.cold[1]:.0f} (median, {m.warm_steps} hot steps)"
    if n_first:
        text += "<br>first: " + ", ".join(
            f"{ms:.0f}" + ("*" if fb != "none" else "") for _, ms, _, fb in m.first_solves[:n_first])
    return text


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
             "4.4-4.9 and the IPOPT rows of Table 4.6; online planning, sections 4.10-4.11, "
             "the mpc_*.yaml files); where a figure and a table row are the "
             "same run, one file serves both. Parameters follow the reference rows B1-B15 of "
             "docs/formulation.md; the values chosen where the thesis is silent are listed below.")
    L.append("")
    L.append("Reproduce (from the repository root; `scripts/figures.sh` does all of this):")
    L.append("")
    L.append("```sh")
    L.append("for f in scenarios/thesis/*.yaml; do")
    L.append('  case "$(basename "$f")" in')
    L.append("    manifest.yaml) ;;")
    L.append('    mpc_hotstart.yaml) ./build/iceplan mpc "$f" --compare-cold ;;')
    L.append('    mpc_*.yaml) ./build/iceplan mpc "$f" ;;')
    L.append('    *) ./build/iceplan solve "$f" ;;')
    L.append("  esac")
    L.append("done")
    L.append(f"/usr/bin/python3 scripts/figures.py --manifest {manifest_rel} --out figures/")
    L.append("/usr/bin/python3 scripts/thesis_table.py")
    L.append("```")
    L.append("")
    n_ran = sum(1 for r in results.values() if r.ran)
    tol_m = float(manifest.get("mpc_closest_tolerance_m", 5.0))
    tol_s = float(manifest.get("mpc_closest_tolerance_s", 3.0))
    diffs = {e["id"]: (mpc_differences(e, results[e["id"]], tol_m, tol_s, radius)
                       if results[e["id"]].is_mpc else differences(e, results[e["id"]]))
             for e in entries}
    n_diff = sum(1 for d in diffs.values() if d)
    L.append(f"{len(entries)} figure panels and table rows; {n_ran} with an iceplan result; "
             f"{n_diff} differ in kind from the thesis (marked **DIFFERS**). \"Overflown\" = a "
             f"planned node within {radius:g} m of the target. Thesis CPU times are from a 2012 "
             "Core2 Duo under Windows with Ipopt 3.8.1: compare orders of magnitude, and "
             "iteration counts as distributions (docs/formulation.md, \"What to expect\").")
    L.append("")

    L.append("## Results")
    L.append("")
    L.append("| id | scenario | thesis: result | thesis it / CPU s | iceplan status | it | wall ms "
             "| min node distance per target, overflown | RK4 dev. m (thesis / iceplan) "
             "| differs in kind |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for e in entries:
        r = results[e["id"]]
        if r.is_mpc:
            continue  # the online-planning table below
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

    online = [e for e in entries if results[e["id"]].is_mpc]
    if online:
        L.append("## Online planning (sections 4.10-4.11)")
        L.append("")
        L.append("Flown with `iceplan mpc` (receding horizon against a simulated world; "
                 "`--compare-cold` for Fig. 4.12). Closest approach is over the flown path "
                 "sampled every RK4 step, to the target's true position and to its last position "
                 "reported to the planner; \"overflown\" = within "
                 f"{radius:g} m of the true position. Solve times are wall milliseconds per step "
                 "(median / p95 over the steps that called Ipopt; * = the step's solve failed and "
                 "it flew a fallback). A closest approach differs in kind when it is more than "
                 f"{tol_m:g} m or {tol_s:g} s from the thesis's.")
        L.append("")
        L.append("| id | scenario | thesis: result | thesis: numbers | steps / failed / fallbacks "
                 "| solve ms median / p95 | median it | iceplan: closest approach per target "
                 "| differs in kind |")
        L.append("|---|---|---|---|---|---|---|---|---|")
        for e in online:
            r = results[e["id"]]
            scen = r.scenario_path or e["scenario"]
            scen_link = f"[{os.path.basename(scen)}]({os.path.relpath(scen, readme_dir)})"
            n_first = len(e.get("thesis_solve_s") or [])
            if r.error:
                steps, solve, it, targets = f"error: {r.error}", "-", "-", "-"
            elif not r.ran or r.mpc is None:
                steps, solve, it, targets = "not run", "-", "-", "-"
            else:
                m = r.mpc
                steps = f"{m.steps} / {m.failed} / {m.fallbacks}"
                if m.failed_steps:
                    steps += f" (step {', '.join(map(str, m.failed_steps))})"
                solve = mpc_solve_cell(r, n_first)
                it = fmt_num(m.it_median)
                if m.cold is not None:
                    it += f"<br>hot {m.cold[2]:g} vs cold {m.cold[3]:g}"
                targets = mpc_target_cell(
                    r, radius, e.get("thesis_open_loop_end_offset_m") is not None)
            d = diffs[e["id"]]
            differs = ("**DIFFERS**: " + "; ".join(d)) if d else ("no" if r.ran else "-")
            ident = f"**{e['id']}**" if d else e["id"]
            L.append("| " + " | ".join(md(c) for c in [
                ident, scen_link, e.get("thesis_says", ""), mpc_thesis_cell(e), steps, solve, it,
                targets, differs]) + " |")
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
        if r.ran and r.mpc is not None:
            state += f" ({r.mpc.steps} steps, {r.mpc.failed} failed)"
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
    # The experiments beyond the thesis (scripts/beyond_thesis.py) write their own tables; the
    # README carries them so that one file answers both "what did the thesis get" and "what
    # changes when the planner knows more".
    beyond = os.path.join(readme_dir, "beyond_the_thesis.md")
    if os.path.exists(beyond):
        with open(beyond, encoding="utf-8") as f:
            L += [line for line in f.read().splitlines() if not line.startswith("<!--")]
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
