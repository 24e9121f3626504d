#!/usr/bin/python3
"""Thesis-style figures from iceplan output directories (docs/outputs.md). Never solves.

    figures.py --manifest scenarios/thesis/manifest.yaml --out figures/ [--format png|pdf|svg]
        Renders every manifest entry that has plot kinds and whose output directory (the
        scenario's `output:`) exists: <id>.<format>, or <id>_<kind>.<format> for an entry
        with several kinds. Entries not solved yet are listed as skipped.

    figures.py OUTDIR... --out DIR [--kinds path,inputs,...] [--format png|pdf|svg]
        Renders the chosen kinds (default: all; `uncertainty` only where uncertainty.csv
        exists) for arbitrary output directories: <dir name>_<kind>.<format>.

Kinds, drawn as the thesis draws them (section 4.2: paths as east vs north, every other
quantity as a zero-order-hold "stair" plot against time, a circle at every node):
    path         planned path; targets (x, labelled), start marked
    path_vs_sim  planned path against the RK4 re-simulation (simulation.csv)
    inputs       acceleration (m/s^2) and bank angle (deg)
    states       speed (m/s) and heading (rad, deg on the right axis)
    uncertainty  information uncertainty of each target (uncertainty.csv)
    distance     distance from the planned nodes to each target's true position p0 + v t

Exit status: 0 all requested figures written; 2 a bad or partial output directory, manifest,
scenario file or argument (each problem is printed, naming the file and the missing column
or field; other entries are still rendered). Run with Debian's /usr/bin/python3 (numpy,
pandas, matplotlib, yaml).
"""

import argparse
import json
import math
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

KINDS = ("path", "path_vs_sim", "inputs", "states", "uncertainty", "distance")
FORMATS = ("png", "pdf", "svg")
DPI = 150
OVERFLIGHT_RADIUS_M = 5.0

CSV_COLUMNS = {
    "waypoints.csv": ["node", "t_s", "north_m", "east_m", "speed_mps", "heading_rad"],
    "inputs.csv": ["node", "t_s", "accel_mps2", "bank_rad"],
    "uncertainty.csv": ["node", "t_s"],  # plus U_<target name>...
    "simulation.csv": ["t_s", "north_m", "east_m", "speed_mps", "heading_rad"],
}
KIND_FILES = {
    "path": ["summary.json", "waypoints.csv"],
    "path_vs_sim": ["summary.json", "waypoints.csv", "simulation.csv"],
    "inputs": ["summary.json", "inputs.csv"],
    "states": ["summary.json", "waypoints.csv"],
    "uncertainty": ["summary.json", "uncertainty.csv"],
    "distance": ["summary.json", "waypoints.csv"],
}
TARGET_FIELDS = ("name", "north_m", "east_m")


class InputError(Exception):
    """A bad or partial input (output directory, manifest, scenario): exit status 2."""


# --------------------------------------------------------------------------------------------
# Reading an output directory


class OutputDir:
    """One iceplan output directory; files are read and validated on first use."""

    def __init__(self, path):
        self.path = path
        self.label = os.path.basename(os.path.normpath(path)) or path
        self._cache = {}

    def _file(self, name):
        return os.path.join(self.path, name)

    def has(self, name):
        return os.path.isfile(self._file(name))

    def _require(self, name):
        if not os.path.isdir(self.path):
            raise InputError(f"{self.path}: not a directory")
        if not self.has(name):
            raise InputError(f"{self.path}: missing {name}")
        return self._file(name)

    def csv(self, name):
        if name in self._cache:
            return self._cache[name]
        path = self._require(name)
        try:
            df = pd.read_csv(path, dtype=str, keep_default_na=False)
        except pd.errors.EmptyDataError:
            raise InputError(f"{path}: empty file (no header row)") from None
        except Exception as exc:  # pandas' parser errors name the line
            raise InputError(f"{path}: unreadable CSV: {exc}") from None
        df.columns = [c.strip() for c in df.columns]
        required = list(CSV_COLUMNS[name])
        if name == "uncertainty.csv":
            ucols = [c for c in df.columns if c.startswith("U_")]
            if not ucols:
                raise InputError(f"{path}: missing column U_<target name> (no uncertainty column)")
            required += ucols
        for col in required:
            if col not in df.columns:
                raise InputError(f"{path}: missing column {col}")
        if len(df) == 0:
            raise InputError(f"{path}: no data rows")
        out = pd.DataFrame(index=df.index)
        for col in required:
            values = pd.to_numeric(df[col].str.strip(), errors="coerce").astype(float)
            bad = ~np.isfinite(values.to_numpy())
            if bad.any():
                row = int(np.flatnonzero(bad)[0])
                raise InputError(f"{path}: column {col}: not a finite number in data row {row + 1}: "
                                 f"{df[col].iloc[row]!r}")
            out[col] = values.astype(float)
        self._cache[name] = out
        return out

    def waypoints(self):
        return self.csv("waypoints.csv")

    def inputs(self):
        df = self.csv("inputs.csv")
        n_wp = len(self.waypoints()) if self.has("waypoints.csv") else len(df)
        if len(df) != n_wp:
            raise InputError(f"{self._file('inputs.csv')}: {len(df)} rows, but waypoints.csv has "
                             f"{n_wp} (one row per node expected in both)")
        return df

    def simulation(self):
        return self.csv("simulation.csv")

    def uncertainty(self):
        return self.csv("uncertainty.csv")

    def summary(self):
        if "summary.json" in self._cache:
            return self._cache["summary.json"]
        path = self._require("summary.json")
        try:
            with open(path, encoding="utf-8") as f:
                data = json.load(f)
        except (OSError, ValueError) as exc:
            raise InputError(f"{path}: invalid JSON: {exc}") from None
        if not isinstance(data, dict):
            raise InputError(f"{path}: expected a JSON object")
        targets = data.get("targets")
        if not isinstance(targets, list):
            raise InputError(f"{path}: missing field targets (a list)")
        for i, t in enumerate(targets):
            if not isinstance(t, dict):
                raise InputError(f"{path}: targets[{i}] is not an object")
            for key in TARGET_FIELDS:
                if key not in t:
                    raise InputError(f"{path}: targets[{i}]: missing field {key}")
            for key in ("north_m", "east_m", "drift_north_mps", "drift_east_mps"):
                if key in t and not _is_number(t[key]):
                    raise InputError(f"{path}: targets[{i}].{key}: not a number")
        self._cache["summary.json"] = data
        return data

    def scenario_name(self):
        return str(self.summary().get("scenario") or self.label)

    def targets(self):
        return self.summary()["targets"]

    def validate(self, kinds):
        """Reads every file the kinds need, so a broken directory fails before any drawing."""
        for kind in kinds:
            for name in KIND_FILES[kind]:
                if name == "summary.json":
                    self.summary()
                elif name == "inputs.csv":
                    self.inputs()
                else:
                    self.csv(name)


def _is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def target_track(target, t):
    """True target position at times t: p0 + v t (docs/outputs.md)."""
    vn = float(target.get("drift_north_mps", 0.0) or 0.0)
    ve = float(target.get("drift_east_mps", 0.0) or 0.0)
    return float(target["north_m"]) + vn * t, float(target["east_m"]) + ve * t


def target_distances(od):
    """{name: distance from each planned node to the target's true position}."""
    wp = od.waypoints()
    t = wp["t_s"].to_numpy()
    out = {}
    for tg in od.targets():
        tn, te = target_track(tg, t)
        out[str(tg["name"])] = np.hypot(wp["north_m"].to_numpy() - tn, wp["east_m"].to_numpy() - te)
    return out


def rk4_deviation_m(od):
    """The summary's RK4 deviation, else the largest node-time deviation computed here."""
    value = od.summary().get("rk4_max_position_deviation_m")
    if _is_number(value):
        return float(value)
    wp, sim = od.waypoints(), od.simulation()
    t = wp["t_s"].to_numpy()
    sn = np.interp(t, sim["t_s"], sim["north_m"])
    se = np.interp(t, sim["t_s"], sim["east_m"])
    return float(np.max(np.hypot(sn - wp["north_m"].to_numpy(), se - wp["east_m"].to_numpy())))


# --------------------------------------------------------------------------------------------
# Drawing

def _title(fig, od, caption):
    head = caption if caption else od.label
    fig.suptitle(f"{head}\nscenario: {od.scenario_name()}", fontsize=10)


def _draw_targets(ax, od, t_end):
    drift_labelled = False
    for i, tg in enumerate(od.targets()):
        name = str(tg["name"])
        n0, e0 = target_track(tg, 0.0)
        drifting = (tg.get("drift_north_mps") or 0.0) != 0.0 or (tg.get("drift_east_mps") or 0.0) != 0.0
        if drifting:
            tt = np.linspace(0.0, t_end, 50)
            tn, te = target_track(tg, tt)
            ax.plot(te, tn, ":", color="tab:red", lw=1.2,
                    label=None if drift_labelled else "target drift p0 + v t (+ at the end)")
            ax.plot(te[-1], tn[-1], "+", color="tab:red", ms=9, mew=1.5)
            drift_labelled = True
        ax.plot(e0, n0, "x", color="tab:red", ms=10, mew=2.2, zorder=5,
                label="targets" if i == 0 else None)
        ax.annotate(name, (e0, n0), xytext=(6, 5), textcoords="offset points",
                    color="tab:red", fontsize=8, zorder=6)


def _draw_start(ax, wp):
    ax.plot(wp["east_m"].iloc[0], wp["north_m"].iloc[0], marker="*", color="tab:green", ms=14,
            mec="black", mew=0.6, ls="none", zorder=6, label="start")


def _path_axes(ax):
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    # below the axes: inside, "best" still covers targets in the middle of a circling path
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2, fontsize=8, frameon=False)


def plot_path(od, caption):
    wp = od.waypoints()
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    ax.plot(wp["east_m"], wp["north_m"], "-o", color="tab:blue", ms=4, mfc="white", lw=1.4,
            label=f"planned path ({len(wp)} nodes)")
    _draw_targets(ax, od, float(wp["t_s"].iloc[-1]))
    _draw_start(ax, wp)
    _path_axes(ax)
    _title(fig, od, caption or "Optimal path")
    return fig


def plot_path_vs_sim(od, caption):
    wp, sim = od.waypoints(), od.simulation()
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    ax.plot(wp["east_m"], wp["north_m"], "-o", color="tab:blue", ms=4, mfc="white", lw=1.4,
            label="optimal path (nodes)")
    ax.plot(sim["east_m"], sim["north_m"], "--", color="tab:orange", lw=1.6,
            label="RK4 simulation, inputs of the optimal path")
    ax.plot(sim["east_m"].iloc[-1], sim["north_m"].iloc[-1], "s", color="tab:orange", ms=5)
    _draw_targets(ax, od, float(wp["t_s"].iloc[-1]))
    _draw_start(ax, wp)
    _path_axes(ax)
    ax.text(0.02, 0.02, f"max position deviation {rk4_deviation_m(od):.2f} m",
            transform=ax.transAxes, fontsize=8, va="bottom",
            bbox=dict(boxstyle="round", fc="white", alpha=0.8))
    _title(fig, od, caption or "Optimal path and RK4 re-simulation")
    return fig


def _stairs(ax, t, y, **kw):
    ax.plot(t, y, drawstyle="steps-post", marker="o", ms=3, mfc="white", **kw)


def plot_inputs(od, caption):
    u = od.inputs()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.0, 5.6), sharex=True)
    _stairs(ax1, u["t_s"], u["accel_mps2"], color="tab:blue")
    ax1.set_ylabel("acceleration (m/s$^2$)")
    _stairs(ax2, u["t_s"], np.degrees(u["bank_rad"]), color="tab:purple")
    ax2.set_ylabel("bank angle (deg)")
    ax2.set_xlabel("time (s)")
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="black", lw=0.6)
    _title(fig, od, caption or "UAV inputs (zero-order hold)")
    fig.tight_layout()
    return fig


def plot_states(od, caption):
    wp = od.waypoints()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.0, 5.6), sharex=True)
    _stairs(ax1, wp["t_s"], wp["speed_mps"], color="tab:blue")
    ax1.set_ylabel("speed (m/s)")
    _stairs(ax2, wp["t_s"], wp["heading_rad"], color="tab:green")
    ax2.set_ylabel("heading (rad, 0 = north)")
    sec = ax2.secondary_yaxis("right", functions=(np.degrees, np.radians))
    sec.set_ylabel("heading (deg)")
    ax2.set_xlabel("time (s)")
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
    _title(fig, od, caption or "UAV speed and heading (zero-order hold)")
    fig.tight_layout()
    return fig


def _legend_below(ax, n, title=None):
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=min(n, 3), fontsize=8,
              frameon=False, title=title, title_fontsize=8)


def plot_uncertainty(od, caption):
    unc = od.uncertainty()
    cols = [c for c in unc.columns if c.startswith("U_")]
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    for c in cols:
        _stairs(ax, unc["t_s"], unc[c], label=c[2:])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("information uncertainty U (-)")
    ax.grid(True, alpha=0.3)
    _legend_below(ax, len(cols), title="target")
    _title(fig, od, caption or "Information uncertainty of each target (zero-order hold)")
    fig.tight_layout()
    return fig


def plot_distance(od, caption):
    wp = od.waypoints()
    dist = target_distances(od)
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    for name, d in dist.items():
        j = int(np.argmin(d))
        _stairs(ax, wp["t_s"], d, label=f"{name} (min {d[j]:.1f} m at {wp['t_s'].iloc[j]:g} s)")
    ax.axhline(OVERFLIGHT_RADIUS_M, color="black", ls=":", lw=1.0,
               label=f"overflight radius {OVERFLIGHT_RADIUS_M:g} m")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("distance to target (m)")
    ax.set_ylim(bottom=-0.03 * max(float(np.max(d)) for d in dist.values()) if dist else 0.0)
    ax.grid(True, alpha=0.3)
    _legend_below(ax, len(dist) + 1)
    _title(fig, od, caption or "Distance from the planned nodes to each target")
    fig.tight_layout()
    return fig


PLOTTERS = {
    "path": plot_path,
    "path_vs_sim": plot_path_vs_sim,
    "inputs": plot_inputs,
    "states": plot_states,
    "uncertainty": plot_uncertainty,
    "distance": plot_distance,
}


def save_atomic(fig, path, fmt):
    """Writes to a temporary name in the target directory, then renames into place."""
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix="." + fmt, dir=directory)
    os.close(fd)
    try:
        fig.savefig(tmp, format=fmt, dpi=DPI, bbox_inches="tight")
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    finally:
        plt.close(fig)


def render(od, kinds, out_dir, stem, fmt, caption=None, suffix_single=False):
    """Validates od for the kinds, then writes one file per kind; returns the paths written."""
    od.validate(kinds)
    written = []
    for kind in kinds:
        name = f"{stem}_{kind}" if (suffix_single or len(kinds) > 1) else stem
        path = os.path.join(out_dir, f"{name}.{fmt}")
        save_atomic(PLOTTERS[kind](od, caption), path, fmt)
        print(f"wrote {path}")
        written.append(path)
    return written


# --------------------------------------------------------------------------------------------
# Manifest

def load_yaml(path, what):
    try:
        with open(path, encoding="utf-8") as f:
            return yaml.safe_load(f)
    except FileNotFoundError:
        raise InputError(f"{path}: {what} not found") from None
    except (OSError, yaml.YAMLError) as exc:
        raise InputError(f"{path}: invalid YAML: {exc}") from None


def repo_root_of(manifest_path):
    """The directory holding `scenarios/` above the manifest (scenarios/thesis/manifest.yaml)."""
    d = os.path.dirname(os.path.abspath(manifest_path))
    while True:
        if os.path.basename(d) == "scenarios":
            return os.path.dirname(d)
        parent = os.path.dirname(d)
        if parent == d:
            return os.getcwd()
        d = parent


def resolve(path, roots):
    """path as given if absolute; else the first of root/path that exists (else under roots[0])."""
    if os.path.isabs(path):
        return path
    for root in roots:
        candidate = os.path.normpath(os.path.join(root, path))
        if os.path.exists(candidate):
            return candidate
    return os.path.normpath(os.path.join(roots[0], path))


def load_manifest(path):
    data = load_yaml(path, "manifest")
    if not isinstance(data, dict) or not isinstance(data.get("entries"), list):
        raise InputError(f"{path}: missing field entries (a list)")
    ids = set()
    for i, e in enumerate(data["entries"]):
        if not isinstance(e, dict):
            raise InputError(f"{path}: entries[{i}] is not a mapping")
        for key in ("id", "scenario", "kinds"):
            if key not in e:
                raise InputError(f"{path}: entries[{i}] ({e.get('id', '?')}): missing field {key}")
        if e["id"] in ids:
            raise InputError(f"{path}: duplicate id {e['id']}")
        ids.add(e["id"])
        kinds = e["kinds"] or []
        if not isinstance(kinds, list) or any(k not in KINDS for k in kinds):
            raise InputError(f"{path}: {e['id']}: kinds must be a list of {', '.join(KINDS)}; "
                             f"got {e['kinds']!r}")
    return data


def scenario_output_dir(entry, roots):
    """(scenario file, its output directory) resolved against roots; see scenario_output."""
    scen_path, out = scenario_output(entry, roots)
    return scen_path, resolve(out, roots)


def scenario_output(entry, roots):
    """(scenario file resolved against roots, its `output:` as written)."""
    scen_path = resolve(entry["scenario"], roots)
    scen = load_yaml(scen_path, f"scenario file of {entry['id']}")
    if not isinstance(scen, dict):
        raise InputError(f"{scen_path}: not a YAML mapping")
    out = scen.get("output")
    if not out:
        name = scen.get("name")
        if not name:
            raise InputError(f"{scen_path}: neither output nor name given")
        out = f"out/{name}"
    return scen_path, str(out)


def run_manifest(args):
    manifest = load_manifest(args.manifest)
    roots = [os.getcwd(), repo_root_of(args.manifest)]
    only = set(args.only.split(",")) if args.only else None
    errors, skipped, written = [], [], []
    for e in manifest["entries"]:
        if only is not None and e["id"] not in only:
            continue
        kinds = list(e["kinds"] or [])
        if not kinds:
            continue
        try:
            _, out_dir = scenario_output_dir(e, roots)
            if not os.path.isdir(out_dir):
                skipped.append(f"{e['id']}: {os.path.relpath(out_dir)} does not exist (not solved yet)")
                continue
            od = OutputDir(os.path.relpath(out_dir))
            caption = f"{e.get('source', e['id'])}: {e.get('caption', '')}".rstrip(": ")
            written += render(od, kinds, args.out, e["id"], args.format, caption)
        except InputError as exc:
            errors.append(f"{e['id']}: {exc}")
    if only is not None:
        unknown = only - {e["id"] for e in manifest["entries"]}
        errors += [f"--only: no entry {u} in {args.manifest}" for u in sorted(unknown)]
    for s in skipped:
        print(f"skipped {s}")
    print(f"{len(written)} file(s) written, {len(skipped)} entr{'y' if len(skipped) == 1 else 'ies'} "
          f"skipped, {len(errors)} error(s)")
    return errors


def run_dirs(args):
    explicit = args.kinds is not None
    kinds = [k.strip() for k in args.kinds.split(",") if k.strip()] if explicit else list(KINDS)
    bad = [k for k in kinds if k not in KINDS]
    if bad or not kinds:
        raise InputError(f"--kinds: unknown kind(s) {', '.join(bad) or '(none given)'}; "
                         f"choose from {', '.join(KINDS)}")
    labels = [os.path.basename(os.path.normpath(d)) or d for d in args.outdirs]
    stems = []
    for d, label in zip(args.outdirs, labels):
        if labels.count(label) > 1:  # two dirs of the same name: use the whole relative path
            label = os.path.normpath(d).strip(os.sep).replace(os.sep, "_")
        stems.append(label)
    errors = []
    for d, stem in zip(args.outdirs, stems):
        od = OutputDir(d)
        if not os.path.isdir(d):
            errors.append(f"{d}: not a directory")
            continue
        these = list(kinds)
        if not explicit and not od.has("uncertainty.csv"):
            these.remove("uncertainty")
            print(f"{d}: no uncertainty.csv (objective is not uncertainty): uncertainty plot skipped")
        try:
            render(od, these, args.out, stem, args.format, suffix_single=True)
        except InputError as exc:
            errors.append(str(exc))
    return errors


def main(argv=None):
    p = argparse.ArgumentParser(
        description="Thesis-style figures from iceplan output directories (never solves).")
    p.add_argument("outdirs", nargs="*", metavar="OUTDIR", help="iceplan output directories")
    p.add_argument("--manifest", help="render the entries of this manifest instead")
    p.add_argument("--out", required=True, help="directory the figures are written to")
    p.add_argument("--kinds", help=f"comma-separated, for OUTDIR mode: {','.join(KINDS)}")
    p.add_argument("--format", default="png", choices=FORMATS)
    p.add_argument("--only", help="manifest mode: comma-separated entry ids to render")
    args = p.parse_args(argv)
    if bool(args.manifest) == bool(args.outdirs):
        p.error("give either --manifest FILE or one or more OUTDIRs")
    if args.manifest and args.kinds:
        p.error("--kinds is for OUTDIR mode; the manifest gives each entry's kinds")
    try:
        errors = run_manifest(args) if args.manifest else run_dirs(args)
    except InputError as exc:
        errors = [str(exc)]
    for e in errors:
        print(f"error: {e}", file=sys.stderr)
    return 2 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
