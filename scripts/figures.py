#!/usr/bin/python3
"""Thesis-style figures from iceplan output directories (docs/outputs.md). Never solves.

    figures.py --manifest scenarios/thesis/manifest.yaml --out figures/ [--format png|pdf|svg]
        Renders every manifest entry that has plot kinds and whose output directory (the
        scenario's `output:`) exists: <id>.<format>, or <id>_<kind>.<format> for an entry
        with several kinds. Entries not solved yet are listed as skipped.

    figures.py OUTDIR... --out DIR [--kinds path,inputs,...] [--format png|pdf|svg]
        Renders the chosen kinds for arbitrary output directories: <dir name>_<kind>.<format>.
        Default: every kind of the directory's command; for `solve` output all the offline
        kinds (`uncertainty` only where uncertainty.csv exists), for `mpc` output (flown.csv)
        all the online kinds (`mpc_uncertainty` only for the uncertainty objective), for a
        team plan (team_summary.json, one file set per UAV in its directory) the team kinds
        (`team_separation` only for two UAVs or more), for a team's flight (team_summary.json
        with "command": "mpc", or flown.csv in every UAV's directory) the team flight kinds
        (`team_mpc_separation` only for two UAVs or more); each UAV's directory is a one-UAV
        plan or flight.

Kinds, drawn as the thesis draws them (section 4.2: paths as east vs north, every other
quantity as a zero-order-hold "stair" plot against time, a circle at every node):
    path         planned path; targets (x, labelled), start marked
    path_vs_sim  planned path against the RK4 re-simulation (simulation.csv)
    inputs       acceleration (m/s^2) and bank angle (deg)
    states       speed (m/s) and heading (rad, deg on the right axis)
    uncertainty  information uncertainty of each target (uncertainty.csv)
    distance     distance from the planned nodes to each target's true position p0 + v t
    field        the field: the route (route.csv) with its visit numbers, the flown (RK4) path,
                 each target's sensor footprint 1/k, green where the flight observed it

Online-planning kinds (output of `iceplan mpc`, thesis 4.10-4.11; the flight is drawn as the
continuous line it is, sampled every RK4 step):
    mpc_path         the first plan (plans.csv, a circle at every node) against the path flown
                     by the receding-horizon loop (flown.csv) and the first plan's inputs flown
                     open loop through the same world (open_loop.csv: Fig. 4.11's comparison
                     under wind); each target's true track over the flight (flown.csv) with its
                     start and end marked, and the re-plan points on the flown path
    mpc_distance     distance from the flown UAV to each target's true position against time
                     (and, for a drifting target, to its last reported position, which is
                     what the planner aims at), the closest approach marked
    mpc_solve        solve wall time (ms) and Ipopt iterations per MPC step (mpc_log.csv); the
                     cold twin of every hot-started step where run with --compare-cold
                     (Fig. 4.12); steps that flew a fallback marked
    mpc_uncertainty  information uncertainty of each target along the flight (true model),
                     beside what the first plan expected

Team kinds (output of `iceplan solve` on a scenario with `uavs:`, the directory holding
team_summary.json; docs/outputs.md):
    team_paths        every UAV's planned path (nodes) and flown path (simulation.csv) in its
                      own colour; the targets filled where the team observed them, named with
                      the UAVs that did; zones, vessel and recovery as for one UAV
    team_uncertainty  the team's information uncertainty of each target (every UAV's
                      uncertainty.csv holds it; the first one's is drawn)
    team_separation   distance between each pair of UAVs against time, flown and at the
                      planned nodes, with separation_m as a line

Team flight kinds (output of `iceplan mpc` on a scenario with `uavs:`: team_summary.json with
"command": "mpc", each UAV's online file set in its directory; docs/outputs.md):
    team_mpc_paths        every UAV's flown path (flown.csv) in its own colour with its re-plan
                          points, red rings where a step flew a fallback (mpc_log.csv's
                          fallback; squares: the plan did not reach the UAV,
                          inject_uav_failures_at_steps); the targets' true tracks (flown.csv),
                          filled where the team observed them, named with the UAVs that did
    team_mpc_separation   distance between each pair of UAVs along the flight (their flown.csv),
                          separation_m as a line, the steps where a UAV flew a fallback marked
    team_mpc_uncertainty  the team's information uncertainty of each target along the flight
                          (flown.csv's U_<target>, the same in every UAV's file; the first one's),
                          beside what the first team plan expected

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
import matplotlib.colors  # noqa: E402
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402
from summary_keys import FILE as SUMMARY_FILE  # noqa: E402
from summary_keys import Mpc, Planner, Recovery, Summary, Target, Vessel, Wind, Zone  # noqa: E402

# The keys of a team plan's team_summary.json read here (iceplan solve on a scenario with
# `uavs:`; the UAVs' own files are in <OUT>/<directory>/), in summary_keys.py's style.
TEAM_FILE = "team_summary.json"


class TeamSummary:
    PATH = ""
    SCENARIO = "scenario"
    SEPARATION_M = "separation_m"
    UAVS = "uavs"
    TEAM = "team"
    TARGETS = "targets"


class TeamUav:
    PATH = "uavs[]"
    NAME = "name"
    DIRECTORY = "directory"
    PATH_LENGTH_M = "path_length_m"


class Team:
    PATH = "team"
    OBSERVED = "observed"
    OVERFLOWN = "overflown"
    TARGETS = "targets"
    MIN_SEPARATION_M = "min_separation_m"
    MIN_SEPARATION_T_S = "min_separation_t_s"
    SEPARATION_VIOLATED = "separation_violated"


class TeamTarget:
    PATH = "targets[]"
    NAME = "name"
    OBSERVED_BY = "observed_by"


TEAM_OBJECTS = (TeamSummary, TeamUav, Team, TeamTarget)


# The keys a team's flight (`iceplan mpc` on a scenario with `uavs:`) adds to team_summary.json
# and figures.py reads (docs/outputs.md "A team's flight"); each UAV's directory then holds a
# one-UAV online file set (flown.csv, mpc_log.csv, ...).
class TeamMpcSummary:
    PATH = ""
    COMMAND = "command"
    INJECT_UAV_FAILURES_AT_STEPS = "inject_uav_failures_at_steps"


class TeamMpcUav:
    PATH = "uavs[]"
    FALLBACKS_PREVIOUS_PLAN = "fallbacks_previous_plan"
    FALLBACKS_STRAIGHT_LEVEL = "fallbacks_straight_level"
    PLANS_LOST = "plans_lost"


TEAM_MPC_OBJECTS = TEAM_OBJECTS + (TeamMpcSummary, TeamMpcUav)

SOLVE_KINDS = ("path", "path_vs_sim", "inputs", "states", "uncertainty", "distance", "field")
MPC_KINDS = ("mpc_path", "mpc_distance", "mpc_solve", "mpc_uncertainty")
TEAM_KINDS = ("team_paths", "team_uncertainty", "team_separation")
TEAM_MPC_KINDS = ("team_mpc_paths", "team_mpc_separation", "team_mpc_uncertainty")
KINDS = SOLVE_KINDS + MPC_KINDS + TEAM_KINDS + TEAM_MPC_KINDS
FORMATS = ("png", "pdf", "svg")
DPI = 150
OVERFLIGHT_RADIUS_M = 5.0

CSV_COLUMNS = {
    "waypoints.csv": ["node", "t_s", "north_m", "east_m", "speed_mps", "heading_rad"],
    "inputs.csv": ["node", "t_s", "accel_mps2", "bank_rad"],
    "uncertainty.csv": ["node", "t_s"],  # plus U_<target name>...
    "simulation.csv": ["t_s", "north_m", "east_m", "speed_mps", "heading_rad"],
    # iceplan mpc (src/mpc/mpc_writers.cpp); flown.csv and open_loop.csv also have, per target of
    # summary.json, <name>_north_m, <name>_east_m and U_<name> (required too, see TARGET_COLUMNS)
    "flown.csv": ["t_s", "north_m", "east_m", "speed_mps", "heading_rad", "accel_mps2", "bank_rad"],
    "open_loop.csv": ["t_s", "north_m", "east_m", "speed_mps", "heading_rad", "accel_mps2",
                      "bank_rad"],
    "plans.csv": ["plan", "step", "node", "t_s", "north_m", "east_m", "speed_mps", "heading_rad",
                  "accel_mps2", "bank_rad"],  # plus U_<target name> of the modelled targets
    "mpc_log.csv": ["step", "t_s", "iterations", "solve_wall_ms", "warm_start"],
    "route.csv": ["visit", "t_s", "north_m", "east_m", "heading_rad"],  # plus the text target
}
# Files that may hold a header only (a route that reaches no target).
MAY_BE_EMPTY = {"route.csv"}
# Required text columns (kept as strings), and optional ones: read where present, an empty
# field is NaN (mpc_log.csv leaves the cold_* fields of a step without a cold twin empty).
TEXT_COLUMNS = {"mpc_log.csv": ["status", "fallback"], "route.csv": ["target"]}
OPTIONAL_COLUMNS = {"mpc_log.csv": ["solved", "cold_iterations", "cold_solve_wall_ms"]}
OPTIONAL_TEXT_COLUMNS = {"mpc_log.csv": ["cold_status", "event"]}
TARGET_COLUMNS = {"flown.csv": ("{}_north_m", "{}_east_m", "U_{}"),
                  "open_loop.csv": ("{}_north_m", "{}_east_m", "U_{}")}
KIND_FILES = {
    "path": [SUMMARY_FILE, "waypoints.csv"],
    "path_vs_sim": [SUMMARY_FILE, "waypoints.csv", "simulation.csv"],
    "inputs": [SUMMARY_FILE, "inputs.csv"],
    "states": [SUMMARY_FILE, "waypoints.csv"],
    "uncertainty": [SUMMARY_FILE, "uncertainty.csv"],
    "distance": [SUMMARY_FILE, "waypoints.csv"],
    "field": [SUMMARY_FILE, "simulation.csv", "route.csv"],
    "mpc_path": [SUMMARY_FILE, "plans.csv", "flown.csv", "open_loop.csv"],
    "mpc_distance": [SUMMARY_FILE, "flown.csv"],
    "mpc_solve": [SUMMARY_FILE, "mpc_log.csv"],
    "mpc_uncertainty": [SUMMARY_FILE, "flown.csv"],
    # a team plan's: team_summary.json, then each UAV's files (TeamDir.validate)
    "team_paths": [TEAM_FILE],
    "team_uncertainty": [TEAM_FILE],
    "team_separation": [TEAM_FILE],
    # a team's flight's: team_summary.json, then each UAV's online files (TeamDir.validate)
    "team_mpc_paths": [TEAM_FILE],
    "team_mpc_separation": [TEAM_FILE],
    "team_mpc_uncertainty": [TEAM_FILE],
}
TARGET_FIELDS = (Target.NAME, Target.NORTH_M, Target.EAST_M)
ZONE_KINDS = ("keep_out", "keep_in")
# summary.json's optional zones, vessel and recovery (docs/outputs.md): (key, type, required)
# with type "number" (finite), "string", "bool" or "number|null". A missing optional key is
# drawn as nothing (or as 0 for a zone's margin and drift, the vessel's speed and course).
ZONE_FIELDS = ((Zone.NAME, "string", True), (Zone.KIND, "string", True),
               (Zone.CENTRE, "string", False), (Zone.NORTH_M, "number", True),
               (Zone.EAST_M, "number", True), (Zone.RADIUS_M, "number", True),
               (Zone.MARGIN_M, "number", False), (Zone.DRIFT_NORTH_MPS, "number", False),
               (Zone.DRIFT_EAST_MPS, "number", False), (Zone.MIN_CLEARANCE_M, "number", False),
               (Zone.VIOLATED, "bool", False))
VESSEL_FIELDS = ((Vessel.NORTH_M, "number", True), (Vessel.EAST_M, "number", True),
                 (Vessel.SPEED_MPS, "number", False), (Vessel.COURSE_RAD, "number", False))
RECOVERY_FIELDS = ((Recovery.RADIUS_M, "number", True), (Recovery.NORTH_M, "number", True),
                   (Recovery.EAST_M, "number", True),
                   (Recovery.FINAL_DISTANCE_M, "number|null", False))
# team_summary.json (TeamDir): its uavs[], team and targets[] entries, checked as above
TEAM_UAV_FIELDS = ((TeamUav.NAME, "string", True), (TeamUav.DIRECTORY, "string", True))
TEAM_FIELDS = ((Team.OBSERVED, "number", False), (Team.OVERFLOWN, "number", False),
               (Team.TARGETS, "number", False), (Team.MIN_SEPARATION_M, "number|null", False),
               (Team.MIN_SEPARATION_T_S, "number|null", False),
               (Team.SEPARATION_VIOLATED, "bool", False))
TEAM_TARGET_FIELDS = ((TeamTarget.NAME, "string", True), (TeamTarget.OBSERVED_BY, "strings", True))
TEAM_MPC_UAV_FIELDS = ((TeamMpcUav.FALLBACKS_PREVIOUS_PLAN, "number", False),
                       (TeamMpcUav.FALLBACKS_STRAIGHT_LEVEL, "number", False),
                       (TeamMpcUav.PLANS_LOST, "number", False))
# Each UAV's files of a team's flight, per team kind (the one-UAV kind whose files it reads)
TEAM_MPC_MEMBER_FILES = {"team_mpc_paths": [SUMMARY_FILE, "flown.csv", "mpc_log.csv"],
                         "team_mpc_separation": [SUMMARY_FILE, "flown.csv", "mpc_log.csv"],
                         "team_mpc_uncertainty": [SUMMARY_FILE, "flown.csv"]}
# Each UAV of a team in its own colour (not the targets' red nor the start's green).
UAV_COLOURS = ("tab:blue", "tab:orange", "tab:purple", "tab:brown", "tab:pink", "tab:cyan")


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
        if name == "plans.csv":
            required += [c for c in df.columns if c.startswith("U_")]
        if name in TARGET_COLUMNS:  # one set per target of summary.json
            for tg in self.targets():
                required += [pattern.format(tg[Target.NAME]) for pattern in TARGET_COLUMNS[name]]
        text = list(TEXT_COLUMNS.get(name, []))
        for col in required + text:
            if col not in df.columns:
                raise InputError(f"{path}: missing column {col}")
        if len(df) == 0 and name not in MAY_BE_EMPTY:
            raise InputError(f"{path}: no data rows")
        out = pd.DataFrame(index=df.index)
        optional = [c for c in OPTIONAL_COLUMNS.get(name, []) if c in df.columns]
        for col in required + optional:
            cells = df[col].str.strip()
            values = pd.to_numeric(cells, errors="coerce").astype(float)
            bad = ~np.isfinite(values.to_numpy())
            if col in optional:
                bad &= (cells != "").to_numpy()  # empty: not given (NaN)
            if bad.any():
                row = int(np.flatnonzero(bad)[0])
                raise InputError(f"{path}: column {col}: not a finite number in data row {row + 1}: "
                                 f"{df[col].iloc[row]!r}")
            out[col] = values.astype(float)
        for col in text + [c for c in OPTIONAL_TEXT_COLUMNS.get(name, []) if c in df.columns]:
            out[col] = df[col].str.strip()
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
        if SUMMARY_FILE in self._cache:
            return self._cache[SUMMARY_FILE]
        path = self._require(SUMMARY_FILE)
        try:
            with open(path, encoding="utf-8") as f:
                data = json.load(f)
        except (OSError, ValueError) as exc:
            raise InputError(f"{path}: invalid JSON: {exc}") from None
        if not isinstance(data, dict):
            raise InputError(f"{path}: expected a JSON object")
        targets = data.get(Summary.TARGETS)
        if not isinstance(targets, list):
            raise InputError(f"{path}: missing field targets (a list)")
        for i, t in enumerate(targets):
            if not isinstance(t, dict):
                raise InputError(f"{path}: targets[{i}] is not an object")
            for key in TARGET_FIELDS:
                if key not in t:
                    raise InputError(f"{path}: targets[{i}]: missing field {key}")
            for key in (Target.NORTH_M, Target.EAST_M, Target.DRIFT_NORTH_MPS,
                        Target.DRIFT_EAST_MPS):
                if key in t and not _is_number(t[key]):
                    raise InputError(f"{path}: targets[{i}].{key}: not a number")
        _check_zone_sections(path, data)
        self._cache[SUMMARY_FILE] = data
        return data

    def scenario_name(self):
        return str(self.summary().get(Summary.SCENARIO) or self.label)

    def targets(self):
        return self.summary()[Summary.TARGETS]

    def zones(self):
        """The zones of summary.json (validated), [] without any."""
        return self.summary().get(Summary.ZONES) or []

    def vessel(self):
        """summary.json's vessel (validated), or None."""
        return self.summary().get(Summary.VESSEL)

    def recovery(self):
        """summary.json's recovery (validated), or None."""
        return self.summary().get(Summary.RECOVERY)

    def validate(self, kinds):
        """Reads every file the kinds need, so a broken directory fails before any drawing."""
        for kind in kinds:
            for name in KIND_FILES[kind]:
                if name == SUMMARY_FILE:
                    self.summary()
                elif name == TEAM_FILE:  # a team kind: this is no team plan
                    self._require(name)
                elif name == "inputs.csv":
                    self.inputs()
                else:
                    self.csv(name)


def _is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


_TYPE_CHECKS = {
    "number": (_is_number, "not a number"),
    "number|null": (lambda x: x is None or _is_number(x), "not a number or null"),
    "string": (lambda x: isinstance(x, str), "not a string"),
    "bool": (lambda x: isinstance(x, bool), "not true or false"),
    "strings": (lambda x: isinstance(x, list) and all(isinstance(v, str) for v in x),
                "not a list of strings"),
    "numbers": (lambda x: isinstance(x, list) and all(_is_number(v) for v in x),
                "not a list of numbers"),
}


def _check_object(path, obj, where, fields):
    """InputError naming the file and key unless obj is an object with fields' types."""
    if not isinstance(obj, dict):
        raise InputError(f"{path}: {where}: not an object")
    for key, kind, required in fields:
        if key not in obj:
            if required:
                raise InputError(f"{path}: {where}: missing field {key}")
            continue
        ok, what = _TYPE_CHECKS[kind]
        if not ok(obj[key]):
            raise InputError(f"{path}: {where}.{key}: {what}")


def _check_zone_sections(path, data):
    """The optional zones, vessel and recovery of a summary.json: absent, or well typed."""
    zones = data.get(Summary.ZONES)
    if zones is not None:
        if not isinstance(zones, list):
            raise InputError(f"{path}: {Summary.ZONES}: not a list")
        for i, z in enumerate(zones):
            where = f"{Summary.ZONES}[{i}]"
            _check_object(path, z, where, ZONE_FIELDS)
            if z[Zone.KIND] not in ZONE_KINDS:
                raise InputError(f"{path}: {where}.{Zone.KIND}: expected one of "
                                 f"{', '.join(ZONE_KINDS)}, got {z[Zone.KIND]!r}")
            if z[Zone.RADIUS_M] <= 0 or z.get(Zone.MARGIN_M, 0.0) < 0:
                raise InputError(f"{path}: {where}: expected radius_m > 0 and margin_m >= 0")
    for key, fields in ((Summary.VESSEL, VESSEL_FIELDS), (Summary.RECOVERY, RECOVERY_FIELDS)):
        if data.get(key) is not None:
            _check_object(path, data[key], key, fields)


class TeamDir:
    """The output directory of a team plan: team_summary.json, and each UAV's one-UAV file set
    in the directory team_summary.json names (OutputDir each). Files are read and validated on
    first use; targets, zones, vessel and recovery are the first UAV's summary.json's with the
    team's observations (observed_by) and the team's worst zone clearance and recovery
    distance, so that the one-UAV drawing functions take a TeamDir where they take an
    OutputDir. A team's flight (`iceplan mpc`: team_summary.json's command "mpc", or every
    UAV's directory holding flown.csv) is one too, drawn with the TEAM_MPC_KINDS."""

    def __init__(self, path):
        self.path = path
        self.label = os.path.basename(os.path.normpath(path)) or path
        self._summary = None
        self._members = None

    @staticmethod
    def is_team(path):
        return os.path.isfile(os.path.join(path, TEAM_FILE))

    def summary(self):
        if self._summary is not None:
            return self._summary
        path = os.path.join(self.path, TEAM_FILE)
        try:
            with open(path, encoding="utf-8") as f:
                data = json.load(f)
        except (OSError, ValueError) as exc:
            raise InputError(f"{path}: invalid JSON: {exc}") from None
        if not isinstance(data, dict):
            raise InputError(f"{path}: expected a JSON object")
        for key in (TeamSummary.UAVS, TeamSummary.TARGETS):
            if not isinstance(data.get(key), list) or not data[key]:
                raise InputError(f"{path}: missing field {key} (a non-empty list)")
        for key, fields in ((TeamSummary.UAVS, TEAM_UAV_FIELDS),
                            (TeamSummary.TARGETS, TEAM_TARGET_FIELDS)):
            for i, entry in enumerate(data[key]):
                _check_object(path, entry, f"{key}[{i}]", fields)
        if data.get(TeamSummary.TEAM) is not None:
            _check_object(path, data[TeamSummary.TEAM], TeamSummary.TEAM, TEAM_FIELDS)
        sep = data.get(TeamSummary.SEPARATION_M)
        if sep is not None and not _is_number(sep):
            raise InputError(f"{path}: {TeamSummary.SEPARATION_M}: not a number")
        command = data.get(TeamMpcSummary.COMMAND)
        if command is not None and not isinstance(command, str):
            raise InputError(f"{path}: {TeamMpcSummary.COMMAND}: not a string")
        if command == "mpc":  # a team's flight: its own keys, where given, well typed
            for i, entry in enumerate(data[TeamSummary.UAVS]):
                _check_object(path, entry, f"{TeamSummary.UAVS}[{i}]", TEAM_MPC_UAV_FIELDS)
            key = TeamMpcSummary.INJECT_UAV_FAILURES_AT_STEPS
            injected = data.get(key)
            if injected is not None:
                _check_object(path, injected, key,
                              tuple((name, "numbers", False) for name in
                                    (injected if isinstance(injected, dict) else {})))
        self._summary = data
        return data

    def is_mpc(self):
        """A team's flight (iceplan mpc): command "mpc", or flown.csv in every UAV's directory."""
        return (self.summary().get(TeamMpcSummary.COMMAND) == "mpc"
                or all(m.has("flown.csv") for _, m in self.members()))

    def kinds(self):
        """The team kinds of this directory: a team flight's, or a team plan's."""
        return TEAM_MPC_KINDS if self.is_mpc() else TEAM_KINDS

    def what(self):
        return (f"a team's flight ({TEAM_FILE}, iceplan mpc)" if self.is_mpc()
                else f"a team plan ({TEAM_FILE})")

    def injected_steps(self, name):
        """The steps whose plan was kept from UAV name (inject_uav_failures_at_steps), a set."""
        injected = self.summary().get(TeamMpcSummary.INJECT_UAV_FAILURES_AT_STEPS) or {}
        return {int(s) for s in injected.get(name, [])}

    def fallback_steps(self, name, od):
        """(mpc_log.csv rows where UAV name flew a fallback, a bool array over them: its plan was
        lost, i.e. the team solved the step but the plan did not reach the UAV)."""
        rows = _fallback_steps(od.csv("mpc_log.csv"))
        lost = rows["step"].astype(int).isin(self.injected_steps(name)).to_numpy()
        if "solved" in rows.columns:  # a step the team did not solve lost no plan
            lost &= (rows["solved"] == 1).to_numpy()
        return rows, lost

    def scenario_name(self):
        return str(self.summary().get(TeamSummary.SCENARIO) or self.label)

    def members(self):
        """[(UAV name, its OutputDir)] in team_summary.json's order."""
        if self._members is None:
            self._members = [(str(u[TeamUav.NAME]),
                              OutputDir(os.path.join(self.path, u[TeamUav.DIRECTORY])))
                             for u in self.summary()[TeamSummary.UAVS]]
        return self._members

    def first(self):
        return self.members()[0][1]

    def separation_m(self):
        """separation_m when the team keeps one (> 0), else None."""
        sep = self.summary().get(TeamSummary.SEPARATION_M)
        return float(sep) if _is_number(sep) and sep > 0 else None

    def team(self):
        return self.summary().get(TeamSummary.TEAM) or {}

    def observed_by(self):
        """{target name: [names of the UAVs that observed it]} (team_summary.json)."""
        return {str(t[TeamTarget.NAME]): list(t[TeamTarget.OBSERVED_BY])
                for t in self.summary()[TeamSummary.TARGETS]}

    def targets(self):
        """The first UAV's summary.json targets (positions, drift, footprint); every target of
        team_summary.json must be among them."""
        targets = self.first().targets()
        names = {str(t[Target.NAME]) for t in targets}
        for name in self.observed_by():
            if name not in names:
                raise InputError(f"{os.path.join(self.path, TEAM_FILE)}: target {name} is not "
                                 f"in {os.path.join(self.first().path, SUMMARY_FILE)}")
        return targets

    def zones(self):
        """The zones with the least clearance of any UAV (violated by any)."""
        zones = [dict(z) for z in self.first().zones()]
        for _, member in self.members()[1:]:
            theirs = {z[Zone.NAME]: z for z in member.zones()}
            for z in zones:
                other = theirs.get(z[Zone.NAME], {})
                c, d = z.get(Zone.MIN_CLEARANCE_M), other.get(Zone.MIN_CLEARANCE_M)
                if _is_number(d) and (not _is_number(c) or d < c):
                    z[Zone.MIN_CLEARANCE_M] = d
                if other.get(Zone.VIOLATED) is True:
                    z[Zone.VIOLATED] = True
        return zones

    def vessel(self):
        return self.first().vessel()

    def recovery(self):
        """The recovery, final_distance_m the farthest UAV's (null if any is not known)."""
        recovery = self.first().recovery()
        if recovery is None:
            return None
        recovery = dict(recovery)
        finals = [(m.recovery() or {}).get(Recovery.FINAL_DISTANCE_M) for _, m in self.members()]
        recovery[Recovery.FINAL_DISTANCE_M] = (max(finals) if all(_is_number(f) for f in finals)
                                               else None)
        return recovery

    def uncertainty_dir(self):
        """The first UAV's OutputDir with an uncertainty.csv (every UAV's holds the team's), or
        None."""
        return next((m for _, m in self.members() if m.has("uncertainty.csv")), None)

    def default_kinds(self):
        if self.is_mpc():
            kinds = list(TEAM_MPC_KINDS)
            if len(self.members()) < 2:
                kinds.remove("team_mpc_separation")
                print(f"{self.path}: one UAV: team_mpc_separation plot skipped")
            return kinds
        kinds = list(TEAM_KINDS)
        if self.uncertainty_dir() is None:
            kinds.remove("team_uncertainty")
            print(f"{self.path}: no uncertainty.csv: team_uncertainty plot skipped")
        if len(self.members()) < 2:
            kinds.remove("team_separation")
            print(f"{self.path}: one UAV: team_separation plot skipped")
        return kinds

    def validate(self, kinds):
        """Reads every file the kinds need, so a broken directory fails before any drawing."""
        self.summary()
        own = self.kinds()
        for kind in kinds:
            if kind in TEAM_KINDS + TEAM_MPC_KINDS and kind not in own:
                other = "a team plan (iceplan solve)" if self.is_mpc() else "a team's flight (iceplan mpc)"
                raise InputError(
                    f"{self.path}: {self.what()}: {kind} is drawn for {other}; this team's "
                    f"kinds are {', '.join(own)}")
            if kind not in own:
                raise InputError(
                    f"{self.path}: {self.what()}: {kind} is drawn for one UAV, from "
                    f"its directory ({', '.join(m.path for _, m in self.members())}); the team's "
                    f"kinds are {', '.join(own)}")
            if kind in TEAM_MPC_MEMBER_FILES:  # each UAV's summary.json and online files
                for _, member in self.members():
                    for name in TEAM_MPC_MEMBER_FILES[kind]:
                        if name == SUMMARY_FILE:
                            member.summary()
                        else:
                            member.csv(name)
            elif kind in ("team_paths", "team_separation"):  # summary, waypoints, simulation
                for _, member in self.members():
                    member.validate(["path_vs_sim"])
            elif kind == "team_uncertainty":
                if self.uncertainty_dir() is None:
                    raise InputError(f"{self.path}: no UAV directory has uncertainty.csv "
                                     f"({', '.join(m.path for _, m in self.members())})")
                self.uncertainty_dir().validate(["uncertainty"])
        if kinds:
            self.targets()
            self.zones()
            self.recovery()


def open_output_dir(path):
    """A TeamDir where path holds team_summary.json, else an OutputDir."""
    return TeamDir(path) if TeamDir.is_team(path) else OutputDir(path)


def target_track(target, t):
    """True target position at times t: p0 + v t (docs/outputs.md)."""
    vn = float(target.get(Target.DRIFT_NORTH_MPS, 0.0) or 0.0)
    ve = float(target.get(Target.DRIFT_EAST_MPS, 0.0) or 0.0)
    return float(target[Target.NORTH_M]) + vn * t, float(target[Target.EAST_M]) + ve * t


def target_distances(od):
    """{name: distance from each planned node to the target's true position}."""
    wp = od.waypoints()
    t = wp["t_s"].to_numpy()
    out = {}
    for tg in od.targets():
        tn, te = target_track(tg, t)
        out[str(tg[Target.NAME])] = np.hypot(wp["north_m"].to_numpy() - tn, wp["east_m"].to_numpy() - te)
    return out


def rk4_deviation_m(od):
    """The summary's RK4 deviation, else the largest node-time deviation computed here."""
    value = od.summary().get(Summary.RK4_MAX_POSITION_DEVIATION_M)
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


def _draw_targets(ax, od, t_end, observed_by=None, tracks=None):
    """Each target at t = 0 (x, named), a drifting one's track to t_end. With observed_by
    ({name: [UAV names]}, a team plan): a dot instead, filled where observed, the observers
    under the name, and the sensor footprint 1/k. With tracks ({name: (north, east)}, a
    flight's true positions from flown.csv): those tracks, from their first sample, instead of
    p0 + v t."""
    drift_labelled = False
    legend = set()
    for i, tg in enumerate(od.targets()):
        name = str(tg[Target.NAME])
        if tracks is not None:
            tn, te = tracks[name]
            n0, e0 = float(tn[0]), float(te[0])
            if _is_drifting(tn, te):
                ax.plot(te, tn, "-", color="tab:red", lw=1.2, alpha=0.8, zorder=3,
                        label=None if drift_labelled else "target true track (+ at the end)")
                ax.plot(te[-1], tn[-1], "+", color="tab:red", ms=11, mew=2.0, zorder=5)
                drift_labelled = True
            drifting = False
        else:
            n0, e0 = target_track(tg, 0.0)
            drifting = ((tg.get(Target.DRIFT_NORTH_MPS) or 0.0) != 0.0
                        or (tg.get(Target.DRIFT_EAST_MPS) or 0.0) != 0.0)
        if drifting:
            tt = np.linspace(0.0, t_end, 50)
            tn, te = target_track(tg, tt)
            ax.plot(te, tn, ":", color="tab:red", lw=1.2,
                    label=None if drift_labelled else "target drift p0 + v t (+ at the end)")
            ax.plot(te[-1], tn[-1], "+", color="tab:red", ms=9, mew=1.5)
            drift_labelled = True
        if observed_by is None:
            ax.plot(e0, n0, "x", color="tab:red", ms=10, mew=2.2, zorder=5,
                    label="targets" if i == 0 else None)
            ax.annotate(name, (e0, n0), xytext=(6, 5), textcoords="offset points",
                        color="tab:red", fontsize=8, zorder=6)
            continue
        by = observed_by.get(name, [])
        what = "target observed (by: under its name)" if by else "target not observed"
        ax.plot(e0, n0, "o", color="tab:red", mfc="tab:red" if by else "white", mew=1.8, ms=8,
                ls="none", zorder=5, label=None if what in legend else what)
        legend.add(what)
        footprint = tg.get("sensor_footprint_m")
        if _is_number(footprint) and footprint > 0:
            ax.add_patch(matplotlib.patches.Circle(
                (e0, n0), footprint, fill=False, ec="tab:red", lw=0.8, ls=":", zorder=2,
                label=None if "footprint" in legend else "sensor footprint 1/k"))
            legend.add("footprint")
        place = {"xytext": (7, 5)}
        if tracks is not None:  # on the side away from the track
            place = _away_from(*tracks[name])
        ax.annotate(f"{name}\n{', '.join(by) if by else 'not observed'}", (e0, n0),
                    textcoords="offset points", color="tab:red", fontsize=8, zorder=6, **place)


def _away_from(north, east, points=8.0):
    """annotate() placement (xytext, ha, va) of a label at a track's start, on the side away
    from where the track goes (right and up where it does not move)."""
    dn, de = float(north[-1] - north[0]), float(east[-1] - east[0])
    norm = math.hypot(dn, de)
    if norm < 1e-6:
        return {"xytext": (7, 5)}
    un, ue = dn / norm, de / norm
    return {"xytext": (-points * ue, -points * un),
            "ha": "right" if ue > 0.3 else "left" if ue < -0.3 else "center",
            "va": "top" if un > 0.3 else "bottom" if un < -0.3 else "center"}


def _zone_centre(zone, t):
    """A zone's centre at times t (its t = 0 centre plus its drift; the vessel's motion for a
    zone on the vessel, as summary.json gives it)."""
    vn = float(zone.get(Zone.DRIFT_NORTH_MPS, 0.0))
    ve = float(zone.get(Zone.DRIFT_EAST_MPS, 0.0))
    return float(zone[Zone.NORTH_M]) + vn * t, float(zone[Zone.EAST_M]) + ve * t


def _vessel_track(vessel, t):
    speed = float(vessel.get(Vessel.SPEED_MPS, 0.0))
    course = float(vessel.get(Vessel.COURSE_RAD, 0.0))
    return (float(vessel[Vessel.NORTH_M]) + speed * math.cos(course) * t,
            float(vessel[Vessel.EAST_M]) + speed * math.sin(course) * t)


def _ship_marker(course_rad):
    """A hull outline (bow ahead) turned to the course, clockwise from north, as marker
    vertices (x east, y north)."""
    hull = [(0.0, 1.0), (0.4, 0.3), (0.4, -1.0), (-0.4, -1.0), (-0.4, 0.3), (0.0, 1.0)]
    c, s = math.cos(course_rad), math.sin(course_rad)
    return [(x * c + y * s, -x * s + y * c) for x, y in hull]


ZONE_STYLE = {  # kind: (colour, filled)
    "keep_out": ("tab:red", True),
    "keep_in": ("tab:green", False),
}


def _zone_circles(ax, zone, n, e, faded, labels, big):
    """The zone's circle and its planning-margin circle centred at (n, e); big ones are
    collected (not yet visible) so that they do not set the axis limits."""
    kind = zone[Zone.KIND]
    colour, filled = ZONE_STYLE[kind]
    fade = 0.35 if faded else 1.0
    r = float(zone[Zone.RADIUS_M])
    margin = float(zone.get(Zone.MARGIN_M, 0.0))
    what = "keep-out zone" if kind == "keep_out" else "keep-in zone"
    if faded:
        what += " at the end"
    label = what if what not in labels else None
    labels.add(what)
    if filled:
        patches = [matplotlib.patches.Circle(
            (e, n), r, fc=matplotlib.colors.to_rgba(colour, 0.08 if faded else 0.2),
            ec=matplotlib.colors.to_rgba(colour, fade), lw=1.3, zorder=1, label=label)]
    else:
        patches = [matplotlib.patches.Circle((e, n), r, fill=False, ec=colour, lw=1.5, ls="--",
                                             alpha=fade, zorder=1, label=label)]
    if margin > 0:
        planning = r + margin if kind == "keep_out" else r - margin
        mlabel = "planning margin" if "margin" not in labels else None
        labels.add("margin")
        patches.append(matplotlib.patches.Circle((e, n), planning, fill=False, ec=colour, lw=0.8,
                                                 ls=":", alpha=fade, zorder=1, label=mlabel))
    for p in patches:
        ax.add_patch(p)
        if big:
            p.set_visible(False)
    return patches if big else []


def _draw_zones(ax, od, t_end, ends="path ends"):
    """Every zone of summary.json (at t = 0, and faded at t_end with its centre's track when it
    moves), the vessel's track to t_end with a ship marker at its end, and the recovery point
    with its radius. Keep-in circles much larger than everything else drawn are left out of
    the axis limits (the view stays on the path). Call after everything else is drawn.
    ends: who ends recovery.final_distance_m away, in the recovery's label."""
    zones, vessel, recovery = od.zones(), od.vessel(), od.recovery()
    if not zones and vessel is None and recovery is None:
        return
    labels, hidden, notes = set(), [], 0
    ax.relim()
    lim = ax.dataLim
    span = max(lim.width, lim.height, 1.0) if np.isfinite(lim.width) else 1.0
    for zone in zones:
        n0, e0 = _zone_centre(zone, 0.0)
        n1, e1 = _zone_centre(zone, t_end)
        moving = math.hypot(n1 - n0, e1 - e0) > 1e-9
        r_out = float(zone[Zone.RADIUS_M]) + (float(zone.get(Zone.MARGIN_M, 0.0))
                                              if zone[Zone.KIND] == "keep_out" else 0.0)
        big = zone[Zone.KIND] == "keep_in" and 2.0 * r_out > 3.0 * span
        hidden += _zone_circles(ax, zone, n0, e0, False, labels, big)
        colour = ZONE_STYLE[zone[Zone.KIND]][0]
        if moving:
            hidden += _zone_circles(ax, zone, n1, e1, True, labels, big)
            if zone.get(Zone.CENTRE) != "vessel":  # the vessel's track is drawn anyway
                ax.plot([e0, e1], [n0, n1], ":", color=colour, lw=1.0, zorder=2,
                        label=None if "track" in labels else "zone centre track (+ at the end)")
                ax.plot(e1, n1, "+", color=colour, ms=7, mew=1.2, zorder=2)
                labels.add("track")
        text = str(zone[Zone.NAME])
        clearance = zone.get(Zone.MIN_CLEARANCE_M)
        if zone.get(Zone.VIOLATED) is True and _is_number(clearance):
            text += f"\nVIOLATED by {-clearance:.1f} m"
        elif _is_number(clearance):
            text += f"\nmin clearance {clearance:.1f} m"
        if big:  # its centre is likely far off: name it in a corner instead
            text = text.replace("\n", ", ")
            ax.text(0.98, 0.98 - 0.06 * notes,
                    f"keep-in {text} (radius {float(zone[Zone.RADIUS_M]):g} m) encloses the view",
                    transform=ax.transAxes, ha="right", va="top", fontsize=7, color=colour,
                    bbox=dict(boxstyle="round", fc="white", alpha=0.7), zorder=8)
            notes += 1
        elif zone[Zone.KIND] == "keep_out":  # inside it
            ax.annotate(text, (e0, n0), ha="center", va="center", fontsize=7, color=colour,
                        zorder=6)
        else:  # above its edge (its centre may be the vessel's)
            ax.annotate(text, (e0, n0 + float(zone[Zone.RADIUS_M])), xytext=(0, 3),
                        textcoords="offset points", ha="center", va="bottom", fontsize=7,
                        color=colour, zorder=6)
    if vessel is not None:
        tt = np.linspace(0.0, t_end, 50)
        vn, ve = _vessel_track(vessel, tt)
        ax.plot(ve, vn, "-", color="navy", lw=1.2, alpha=0.7, zorder=3,
                label=f"vessel track to {t_end:g} s (o start)")
        ax.plot(ve[0], vn[0], "o", color="navy", mfc="white", ms=5, zorder=4)
        ax.plot(ve[-1], vn[-1], marker=_ship_marker(float(vessel.get(Vessel.COURSE_RAD, 0.0))),
                color="navy", ms=13,
                mec="black", mew=0.6, ls="none", zorder=6, label="vessel at the end")
    if recovery is not None:
        rn, re_ = float(recovery[Recovery.NORTH_M]), float(recovery[Recovery.EAST_M])
        radius = float(recovery[Recovery.RADIUS_M])
        final = recovery.get(Recovery.FINAL_DISTANCE_M)
        label = f"recovery point, radius {radius:g} m"
        if _is_number(final):
            label += f" ({ends} {final:.1f} m away)"
        ax.add_patch(matplotlib.patches.Circle((re_, rn), radius, fill=False, ec="darkcyan",
                                               lw=1.2, ls="-.", zorder=2))
        ax.plot(re_, rn, "P", color="darkcyan", ms=8, mec="black", mew=0.5, ls="none",
                zorder=5, label=label)
    if hidden:  # limits from everything but the big keep-in circles
        ax.relim(visible_only=True)
        ax.autoscale_view()
        ax.set_autoscale_on(False)
        for p in hidden:
            p.set_visible(True)


def _draw_start(ax, wp, color="tab:green", label="start"):
    ax.plot(wp["east_m"].iloc[0], wp["north_m"].iloc[0], marker="*", color=color, ms=14,
            mec="black", mew=0.6, ls="none", zorder=6, label=label)


def _draw_planned(ax, wp, label, color="tab:blue", ms=4, lw=1.4):
    """The planned path: a circle at every node."""
    ax.plot(wp["east_m"], wp["north_m"], "-o", color=color, ms=ms, mfc="white", lw=lw,
            label=label)


def _draw_flown(ax, sim, label, color="tab:orange", **style):
    """The RK4 re-simulation (simulation.csv), a square where it ends; style: the line's
    (default dashed, 1.6 wide)."""
    style = {"ls": "--", "lw": 1.6, **style}
    ax.plot(sim["east_m"], sim["north_m"], color=color, label=label, **style)
    ax.plot(sim["east_m"].iloc[-1], sim["north_m"].iloc[-1], "s", color=color, ms=5)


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
    _draw_planned(ax, wp, f"planned path ({len(wp)} nodes)")
    _draw_targets(ax, od, float(wp["t_s"].iloc[-1]))
    _draw_start(ax, wp)
    _draw_zones(ax, od, float(wp["t_s"].iloc[-1]))
    _path_axes(ax)
    _title(fig, od, caption or "Optimal path")
    return fig


def plot_path_vs_sim(od, caption):
    wp, sim = od.waypoints(), od.simulation()
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    _draw_planned(ax, wp, "optimal path (nodes)")
    _draw_flown(ax, sim, "RK4 simulation, inputs of the optimal path")
    _draw_targets(ax, od, float(wp["t_s"].iloc[-1]))
    _draw_start(ax, wp)
    _draw_zones(ax, od, float(wp["t_s"].iloc[-1]))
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


def plot_uncertainty(od, caption, labels=None):
    """labels: {target name: its legend entry}, default the name."""
    unc = od.uncertainty()
    cols = [c for c in unc.columns if c.startswith("U_")]
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    for c in cols:
        _stairs(ax, unc["t_s"], unc[c], label=(labels or {}).get(c[2:], c[2:]))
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


# --------------------------------------------------------------------------------------------
# Online planning (iceplan mpc)

def _first_plan(od):
    """The rows of the first plan in plans.csv (plan 0: the first step that solved)."""
    plans = od.csv("plans.csv")
    first = plans[plans["plan"] == plans["plan"].min()].sort_values("node")
    return first.reset_index(drop=True)


def _mpc_settings(od):
    mpc = od.summary().get(Summary.MPC)
    return mpc if isinstance(mpc, dict) else {}


def _flown_track(od, name, df=None):
    df = od.csv("flown.csv") if df is None else df
    return df[f"{name}_north_m"].to_numpy(), df[f"{name}_east_m"].to_numpy()


def _report_times(od, t_end):
    """Times the planner heard the targets (every mpc.target_update_every_s from 0, before the
    flight ends; src/mpc/beliefs.cpp), or []."""
    every = _mpc_settings(od).get(Mpc.TARGET_UPDATE_EVERY_S)
    if not _is_number(every) or every <= 0:
        return np.array([])
    times = np.arange(0.0, t_end + 1e-9, float(every))
    return times[times < t_end - 1e-9] if len(times) > 1 else times


_COMPASS = ("north", "north-northeast", "northeast", "east-northeast", "east", "east-southeast",
            "southeast", "south-southeast", "south", "south-southwest", "southwest",
            "west-southwest", "west", "west-northwest", "northwest", "north-northwest")


def _wind_text(summary):
    """'wind 5 m/s from the north' (the direction it blows from), or None in still air."""
    wind = summary.get(Summary.WIND) or {}
    wn = float(wind.get(Wind.NORTH_MPS, 0.0) or 0.0)
    we = float(wind.get(Wind.EAST_MPS, 0.0) or 0.0)
    if not (wn or we):
        return None
    bearing_from = math.degrees(math.atan2(-we, -wn)) % 360.0
    text = f"wind {math.hypot(wn, we):g} m/s from the {_COMPASS[int(round(bearing_from / 22.5)) % 16]}"
    if (summary.get(Summary.PLANNER) or {}).get(Planner.WIND) == "none":
        text += ", unknown to the planner"
    return text


def _is_drifting(north, east):
    return float(np.hypot(north[-1] - north[0], east[-1] - east[0])) > 1e-6


def _fallback_steps(log):
    """Rows of mpc_log.csv whose step flew a fallback (its own solve gave no plan)."""
    return log[log["fallback"] != "none"]


def plot_mpc_path(od, caption):
    flown, open_loop = od.csv("flown.csv"), od.csv("open_loop.csv")
    first = _first_plan(od)
    t_end = float(flown["t_s"].iloc[-1])
    fig, ax = plt.subplots(figsize=(6.8, 6.6))
    step0 = int(first["step"].iloc[0])
    when = "" if step0 == 0 else f", step {step0} at t = {first['t_s'].iloc[0]:g} s"
    ax.plot(first["east_m"], first["north_m"], "-o", color="tab:blue", ms=4, mfc="white", lw=1.3,
            label=f"first plan ({len(first)} nodes{when})", zorder=3)
    # open_loop.csv flies step 0's inputs: the first plan's, unless step 0's solve failed
    open_label = "first plan's inputs flown open loop"
    if step0 != 0:
        fallback = "no plan"
        if od.has("mpc_log.csv"):
            log0 = od.csv("mpc_log.csv")
            log0 = log0[log0["step"] == 0]
            if len(log0):
                fallback = str(log0["fallback"].iloc[0]).replace("_", " ")
        open_label = f"step 0's inputs flown open loop\n(its solve failed: {fallback})"
    ax.plot(open_loop["east_m"], open_loop["north_m"], "--", color="tab:orange", lw=1.6,
            label=open_label, zorder=2)
    ax.plot(open_loop["east_m"].iloc[-1], open_loop["north_m"].iloc[-1], "s", color="tab:orange",
            ms=5, zorder=2)
    ax.plot(flown["east_m"], flown["north_m"], "-", color="tab:purple", lw=2.0,
            label="flown (re-planned)", zorder=4)
    ax.plot(flown["east_m"].iloc[-1], flown["north_m"].iloc[-1], "s", color="tab:purple", ms=5,
            zorder=4)
    if od.has("mpc_log.csv"):  # where each re-plan started; red rings: that step's solve failed
        log = od.csv("mpc_log.csv")
        t = log["t_s"].to_numpy()
        n = np.interp(t, flown["t_s"], flown["north_m"])
        e = np.interp(t, flown["t_s"], flown["east_m"])
        ax.plot(e, n, "o", color="tab:purple", ms=3.5, ls="none", zorder=5,
                label=f"re-plan points ({len(log)} steps)")
        bad = (log["fallback"] != "none").to_numpy()
        if bad.any():
            ax.plot(e[bad], n[bad], "o", mfc="none", mec="red", ms=9, mew=1.4, ls="none",
                    zorder=6, label=f"step flew a fallback ({int(bad.sum())})")
    reports = _report_times(od, t_end)
    tracked_labelled = reported_labelled = False
    for i, tg in enumerate(od.targets()):
        name = str(tg[Target.NAME])
        tn, te = _flown_track(od, name, flown)
        if _is_drifting(tn, te):
            ax.plot(te, tn, "-", color="tab:red", lw=1.2, alpha=0.8, zorder=3,
                    label=None if tracked_labelled else "target true track (x start, + end)")
            ax.plot(te[-1], tn[-1], "+", color="tab:red", ms=11, mew=2.0, zorder=5)
            tracked_labelled = True
            if 1 < len(reports) <= 60:
                rn = np.interp(reports, flown["t_s"], tn)
                re_ = np.interp(reports, flown["t_s"], te)
                every = _mpc_settings(od).get(Mpc.TARGET_UPDATE_EVERY_S)
                few = len(reports) <= 6
                ax.plot(re_, rn, "o" if few else ".", color="tab:red", ms=4 if few else 3.5,
                        ls="none", zorder=5,
                        label=None if reported_labelled else f"reported to the planner (every {every:g} s)")
                if few:  # label each report with its time
                    for tr, n_r, e_r in zip(reports[1:], rn[1:], re_[1:]):
                        ax.annotate(f"{tr:g} s", (e_r, n_r), xytext=(5, -3), textcoords="offset points",
                                    color="tab:red", fontsize=7, zorder=7)
                reported_labelled = True
        ax.plot(te[0], tn[0], "x", color="tab:red", ms=10, mew=2.2, zorder=6,
                label="targets" if i == 0 else None)
        ax.annotate(name, (te[0], tn[0]), xytext=(6, -11), textcoords="offset points",
                    color="tab:red", fontsize=8, zorder=7)
    ax.plot(flown["east_m"].iloc[0], flown["north_m"].iloc[0], marker="*", color="tab:green",
            ms=14, mec="black", mew=0.6, ls="none", zorder=7, label="start")
    _draw_zones(ax, od, t_end)
    notes = [f"{t_end:g} s flight", "squares: path ends"]
    wind = _wind_text(od.summary())
    if wind:
        notes.insert(1, wind)
    ax.text(0.02, 0.02, "\n".join(notes), transform=ax.transAxes, fontsize=8, va="bottom",
            bbox=dict(boxstyle="round", fc="white", alpha=0.8), zorder=8)
    _path_axes(ax)
    _title(fig, od, caption or "First plan, flown path and open-loop flight")
    return fig


def plot_mpc_distance(od, caption):
    flown = od.csv("flown.csv")
    t = flown["t_s"].to_numpy()
    n, e = flown["north_m"].to_numpy(), flown["east_m"].to_numpy()
    reports = _report_times(od, float(t[-1]))
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    top = 0.0
    for i, tg in enumerate(od.targets()):
        name, c = str(tg[Target.NAME]), colours[i % len(colours)]
        tn, te = _flown_track(od, name, flown)
        d = np.hypot(n - tn, e - te)
        j = int(np.argmin(d))
        ax.plot(t, d, "-", color=c, lw=1.6, label=f"{name}, true position (min {d[j]:.1f} m at {t[j]:g} s)")
        ax.plot(t[j], d[j], "o", color=c, ms=6, mec="black", mew=0.6, zorder=5)
        top = max(top, float(d.max()))
        if _is_drifting(tn, te) and len(reports) > 0:
            # the last report at or before each sample: the target the planner aims at
            k = np.clip(np.searchsorted(reports, t + 1e-9, side="right") - 1, 0, len(reports) - 1)
            rn = np.interp(reports, t, tn)[k]
            re_ = np.interp(reports, t, te)[k]
            dr = np.hypot(n - rn, e - re_)
            jr = int(np.argmin(dr))
            ax.plot(t, dr, "--", color=c, lw=1.1, alpha=0.85,
                    label=f"{name}, last reported position (min {dr[jr]:.1f} m at {t[jr]:g} s)")
            top = max(top, float(dr.max()))
    ax.axhline(OVERFLIGHT_RADIUS_M, color="black", ls=":", lw=1.0,
               label=f"overflight radius {OVERFLIGHT_RADIUS_M:g} m")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("distance from the flown UAV (m)")
    ax.set_xlim(t[0], t[-1])
    ax.set_ylim(bottom=-0.03 * top if top > 0 else 0.0)
    ax.grid(True, alpha=0.3)
    n_entries = len(ax.get_legend_handles_labels()[0])
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=1 if n_entries > 2 else n_entries,
              fontsize=8, frameon=False)
    _title(fig, od, caption or "Distance from the flown path to each target")
    fig.tight_layout()
    return fig


def plot_mpc_solve(od, caption):
    log = od.csv("mpc_log.csv")
    step = log["step"].to_numpy()
    has_cold = "cold_iterations" in log.columns and np.isfinite(log["cold_iterations"]).any()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.0, 6.0), sharex=True)
    warm = log["warm_start"].to_numpy() != 0
    bad = (log["fallback"] != "none").to_numpy()
    for ax, col, cold_col in ((ax1, "solve_wall_ms", "cold_solve_wall_ms"),
                              (ax2, "iterations", "cold_iterations")):
        y = log[col].to_numpy()
        ax.plot(step, y, "-o", color="tab:blue", ms=5, lw=1.4,
                label="flown solve (hot start)" if warm.any() else "flown solve")
        if warm.any() and (~warm).any():
            ax.plot(step[~warm], y[~warm], "o", color="tab:blue", mfc="white", ms=5, ls="none",
                    zorder=4, label="flown solve, cold start (no previous plan)")
        if has_cold:
            yc = log[cold_col].to_numpy()
            ax.plot(step, yc, "--s", color="tab:orange", ms=4.5, lw=1.2,
                    label="cold start from the same state (not flown)")
        if bad.any():
            ax.plot(step[bad], y[bad], "x", color="red", ms=11, mew=2.2, ls="none", zorder=6,
                    label="solve failed: fallback flown")
            for s in step[bad]:
                ax.axvspan(s - 0.5, s + 0.5, color="red", alpha=0.08, lw=0)
        ax.set_ylim(bottom=0.0)
        ax.grid(True, alpha=0.3)
    budget = _mpc_settings(od).get(Mpc.MAX_CPU_TIME_S)
    if _is_number(budget) and budget > 0:
        ax1.axhline(1000.0 * budget, color="black", ls=":", lw=1.0,
                    label=f"CPU budget per solve ({1000.0 * budget:g} ms)")
    ax1.set_ylabel("solve wall time (ms)")
    ax2.set_ylabel("Ipopt iterations")
    every = _mpc_settings(od).get(Mpc.REPLAN_EVERY_S)
    ax2.set_xlabel("MPC step" + (f" (re-plan every {every:g} s)" if _is_number(every) else ""))
    ax2.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    ax2.set_xlim(step.min() - 0.6, step.max() + 0.6)
    if _is_number(every):
        sec = ax1.secondary_xaxis("top", functions=(lambda x: x * every, lambda x: x / every))
        sec.set_xlabel("flight time at the solve (s)")
    handles, labels = ax1.get_legend_handles_labels()
    s = od.summary()
    n_bad = int(bad.sum())
    tally = (f"{s.get(Summary.STEPS, len(log))} steps, {s.get(Summary.FAILURES, n_bad)} failed, "
             f"{n_bad} fallback{'' if n_bad == 1 else 's'} flown")
    ax2.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2,
               fontsize=8, frameon=False, title=tally, title_fontsize=8)
    _title(fig, od, caption or "Solve time and iterations per MPC step")
    fig.tight_layout()
    return fig


def plot_mpc_uncertainty(od, caption, labels=None):
    """labels: {target name: its legend entry}, default the name."""
    flown = od.csv("flown.csv")
    first = _first_plan(od) if od.has("plans.csv") else None
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, tg in enumerate(od.targets()):
        name, c = str(tg[Target.NAME]), colours[i % len(colours)]
        label = (labels or {}).get(name, name)
        ax.plot(flown["t_s"], flown[f"U_{name}"], "-", color=c, lw=1.6, label=f"{label}, flown")
        if first is not None and f"U_{name}" in first.columns:
            ax.plot(first["t_s"], first[f"U_{name}"], "--o", color=c, lw=1.0, ms=3, mfc="white",
                    alpha=0.8, label=f"{label}, first plan")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("information uncertainty U (-)")
    ax.set_xlim(flown["t_s"].iloc[0], flown["t_s"].iloc[-1])
    ax.grid(True, alpha=0.3)
    # column-major: one column per target (flown above first plan) where the plan has U
    n_entries = len(ax.get_legend_handles_labels()[0])
    per_target = n_entries // max(1, len(od.targets()))
    _legend_below(ax, len(od.targets()) if per_target == 2 else n_entries, title="target")
    _title(fig, od, caption or "Information uncertainty of each target along the flight")
    fig.tight_layout()
    return fig


def plot_field(od, caption):
    """The field: route with visit numbers, flown path, footprints (observed or not)."""
    sim, route, summary = od.simulation(), od.csv("route.csv"), od.summary()
    fig, ax = plt.subplots(figsize=(7.0, 6.4))
    start = summary.get("start", {})
    rn = [start.get("north_m", 0.0)] + list(route["north_m"])
    re_ = [start.get("east_m", 0.0)] + list(route["east_m"])
    ax.plot(re_, rn, "--", color="0.55", lw=1.0, label=f"route ({len(route)} visits)")
    for _, row in route.iterrows():
        ax.annotate(str(int(row["visit"])), (row["east_m"], row["north_m"]), xytext=(6, 6),
                    textcoords="offset points", fontsize=8, color="0.3")
    ax.plot(sim["east_m"], sim["north_m"], "-", color="tab:blue", lw=1.4, label="flown (RK4)")
    t_end = float(sim["t_s"].iloc[-1])
    observed = 0
    for tg in summary.get("targets", []):
        n1, e1 = target_track(tg, t_end)
        seen = bool(tg.get("observed", False))
        observed += seen
        colour = "tab:green" if seen else "tab:red"
        footprint = tg.get("sensor_footprint_m")
        if footprint:
            ax.add_patch(plt.Circle((e1, n1), footprint, fill=False, color=colour, lw=0.8))
        ax.plot(e1, n1, "x", color=colour, ms=6)
    ax.plot([], [], "x", color="tab:green", label="observed (within 1/k)")
    ax.plot([], [], "x", color="tab:red", label="not observed")
    _draw_zones(ax, od, t_end)
    ax.plot(start.get("east_m", 0.0), start.get("north_m", 0.0), "k^", ms=7, label="start")
    _path_axes(ax)
    ax.text(0.02, 0.02, f"{observed} of {len(summary.get('targets', []))} observed",
            transform=ax.transAxes, fontsize=8, va="bottom",
            bbox=dict(boxstyle="round", fc="white", alpha=0.8))
    _title(fig, od, caption or "Field: route, flown path and observations")
    return fig


# --------------------------------------------------------------------------------------------
# A team plan (TeamDir: team_summary.json and one file set per UAV)

def _uav_colours(team):
    return {name: UAV_COLOURS[i % len(UAV_COLOURS)] for i, (name, _) in enumerate(team.members())}


def _team_note(team, observed=True):
    """'2 of 3 targets observed ...' (unless not observed) and the closest approach of two
    UAVs, from team_summary.json's team (lines left out where it lacks the keys)."""
    s, lines = team.team(), []
    if observed and _is_number(s.get(Team.OBSERVED)) and _is_number(s.get(Team.TARGETS)):
        line = f"{s[Team.OBSERVED]:g} of {s[Team.TARGETS]:g} targets observed (within 1/k)"
        if _is_number(s.get(Team.OVERFLOWN)):
            line += f", {s[Team.OVERFLOWN]:g} overflown"
        lines.append(line)
    if _is_number(s.get(Team.MIN_SEPARATION_M)):
        line = f"closest two UAVs: {s[Team.MIN_SEPARATION_M]:.2f} m"
        if _is_number(s.get(Team.MIN_SEPARATION_T_S)):
            line += f" at {s[Team.MIN_SEPARATION_T_S]:g} s"
        if team.separation_m() is not None:
            line += f" (separation_m {team.separation_m():g})"
        if s.get(Team.SEPARATION_VIOLATED) is True:
            line += ": VIOLATED"
        lines.append(line)
    return lines


def plot_team_paths(team, caption):
    """Every UAV's planned path (nodes) and flown path (RK4, the wide pale line beneath) in its
    own colour; the targets filled where the team observed them, named with the observers."""
    fig, ax = plt.subplots(figsize=(7.0, 6.6))
    colours = _uav_colours(team)
    lengths = {u[TeamUav.NAME]: u.get(TeamUav.PATH_LENGTH_M)
               for u in team.summary()[TeamSummary.UAVS]}
    t_end, deviation = 0.0, 0.0
    for name, od in team.members():
        wp, sim, c = od.waypoints(), od.simulation(), colours[name]
        flown = f"{name}: flown (RK4)"
        if _is_number(lengths.get(name)):
            flown += f", {lengths[name]:.0f} m"
        _draw_flown(ax, sim, flown, color=c, ls="-", lw=4.5, alpha=0.3)
        _draw_planned(ax, wp, f"{name}: planned ({len(wp)} nodes)", color=c, ms=2.5, lw=1.1)
        _draw_start(ax, wp, color=c, label=None)
        t_end = max(t_end, float(wp["t_s"].iloc[-1]))
        deviation = max(deviation, rk4_deviation_m(od))
    ax.plot([], [], marker="*", color="white", mec="black", mew=0.6, ms=14, ls="none",
            label="start (in the UAV's colour)")
    _draw_targets(ax, team, t_end, observed_by=team.observed_by())
    _draw_zones(ax, team, t_end, ends="farthest UAV ends")
    _path_axes(ax)
    notes = _team_note(team) + [f"max RK4 position deviation {deviation:.2f} m; "
                                "squares: where the flown paths end"]
    ax.get_legend().set_title("\n".join(notes), prop={"size": 8})  # below: the starts stay clear
    _title(fig, team, caption or "Team plan: every UAV's planned and flown path")
    return fig


def plot_team_uncertainty(team, caption):
    """The team's uncertainty of each target (every UAV's uncertainty.csv holds it)."""
    labels = {name: f"{name} ({'observed by ' + ', '.join(by) if by else 'not observed'})"
              for name, by in team.observed_by().items()}
    return plot_uncertainty(team.uncertainty_dir(), caption or (
        f"Team ({len(team.members())} UAVs): information uncertainty of each target "
        "(zero-order hold)"), labels)


def _flown_distance(sa, sb):
    """(t, distance) between two flights (t_s, north_m, east_m each) on the union of their
    times where both fly: row by row where they are sampled at the same times."""
    t = np.union1d(sa["t_s"], sb["t_s"])
    t = t[(t >= max(sa["t_s"].iloc[0], sb["t_s"].iloc[0]))
          & (t <= min(sa["t_s"].iloc[-1], sb["t_s"].iloc[-1]))]
    d = np.hypot(
        np.interp(t, sa["t_s"], sa["north_m"]) - np.interp(t, sb["t_s"], sb["north_m"]),
        np.interp(t, sa["t_s"], sa["east_m"]) - np.interp(t, sb["t_s"], sb["east_m"]))
    return t, d


def _pair_distances(team):
    """[(UAV a, UAV b, flown t, flown distance, node t, planned node distance)] of each pair:
    flown from the simulation.csv files (on the union of their times), planned at a's nodes;
    for a team's flight, from the flown.csv files, node t and distance None."""
    members, pairs = team.members(), []
    for i in range(len(members)):
        for j in range(i + 1, len(members)):
            (a, oa), (b, ob) = members[i], members[j]
            if team.is_mpc():
                t, d = _flown_distance(oa.csv("flown.csv"), ob.csv("flown.csv"))
                pairs.append((a, b, t, d, None, None))
                continue
            t, d = _flown_distance(oa.simulation(), ob.simulation())
            wa, wb = oa.waypoints(), ob.waypoints()
            tn = wa["t_s"].to_numpy()
            dn = np.hypot(wa["north_m"].to_numpy() - np.interp(tn, wb["t_s"], wb["north_m"]),
                          wa["east_m"].to_numpy() - np.interp(tn, wb["t_s"], wb["east_m"]))
            pairs.append((a, b, t, d, tn, dn))
    return pairs


def plot_team_separation(team, caption, marks=()):
    """Distance between each pair of UAVs against time: flown (RK4, the closest marked) and at
    the planned nodes (a team plan's), with separation_m as a line; where the UAVs part far
    beyond separation_m, a second panel shows the range up to 3 separation_m. marks: [(t,
    text)] drawn as red vertical lines, named at the top (a team flight's fallback steps)."""
    pairs = _pair_distances(team)
    sep = team.separation_m()
    top = max(float(np.max(p[3])) for p in pairs)
    zoom = sep is not None and top > 6.0 * sep
    fig, axes = plt.subplots(2 if zoom else 1, 1, figsize=(7.0, 6.6 if zoom else 4.6),
                             sharex=True, squeeze=False, gridspec_kw={"height_ratios": [3, 2]}
                             if zoom else None)
    axes = list(axes[:, 0])
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for n_ax, ax in enumerate(axes):
        for k, (a, b, t, d, tn, dn) in enumerate(pairs):
            c, m, first = colours[k % len(colours)], int(np.argmin(d)), n_ax == 0
            ax.plot(t, d, "-", color=c, lw=1.6,
                    label=f"{a} - {b}, flown (min {d[m]:.2f} m at {t[m]:g} s)" if first else None)
            ax.plot(t[m], d[m], "o", color=c, ms=6, mec="black", mew=0.6, zorder=5)
            if tn is not None:
                ax.plot(tn, dn, "o", color=c, ms=2.5, mfc="white", ls="none", alpha=0.8,
                        label=f"{a} - {b}, planned nodes" if first else None)
        if sep is not None:
            ax.axhline(sep, color="black", ls=":", lw=1.0,
                       label=f"separation_m {sep:g} m" if n_ax == 0 else None)
        for k, (tm, text) in enumerate(marks):
            ax.axvline(tm, color="red", ls="--", lw=0.9, alpha=0.7, zorder=1,
                       label="step start where a UAV flew a fallback" if n_ax == 0 and k == 0
                       else None)
            if n_ax == 0:  # up from the bottom: the notes are at the top left
                ax.annotate(text, (tm, 0.0), xycoords=("data", "axes fraction"), xytext=(2, 3),
                            textcoords="offset points", ha="left", va="bottom", fontsize=7,
                            color="red", rotation=90, zorder=8)
        ax.set_ylabel("distance between the UAVs (m)")
        ax.set_ylim(bottom=0.0)
        ax.grid(True, alpha=0.3)
    if zoom:
        axes[1].set_ylim(0.0, 3.0 * sep)
        axes[1].set_ylabel("close range (m)")
    axes[-1].set_xlabel("time (s)")
    notes = _team_note(team, observed=False)
    if notes:
        axes[0].text(0.02, 0.97, "\n".join(notes), transform=axes[0].transAxes, fontsize=8,
                     va="top", bbox=dict(boxstyle="round", fc="white", alpha=0.8), zorder=8)
    handles, labels = axes[0].get_legend_handles_labels()
    axes[-1].legend(handles, labels, loc="upper center",
                    bbox_to_anchor=(0.5, -0.2 if zoom else -0.14),
                    ncol=1 if len(labels) <= 3 else 2, fontsize=8, frameon=False)
    _title(fig, team, caption or "Distance between the UAVs")
    fig.tight_layout()
    return fig


# A team's flight (iceplan mpc on a scenario with `uavs:`; TeamDir.is_mpc)

def _team_fallback_note(team):
    """'bravo fell back: previous plan at 1 step, 1 plan lost', a line per UAV that flew a
    fallback (team_summary.json's uavs[])."""
    lines = []
    for u in team.summary()[TeamSummary.UAVS]:
        parts = [(u.get(TeamMpcUav.FALLBACKS_PREVIOUS_PLAN), "previous plan"),
                 (u.get(TeamMpcUav.FALLBACKS_STRAIGHT_LEVEL), "straight and level")]
        said = [f"{what} at {n:g} step{'' if n == 1 else 's'}" for n, what in parts
                if _is_number(n) and n > 0]
        lost = u.get(TeamMpcUav.PLANS_LOST)
        if _is_number(lost) and lost > 0:
            said.append(f"{lost:g} plan{'' if lost == 1 else 's'} lost")
        if said:
            lines.append(f"{u[TeamUav.NAME]} fell back: {', '.join(said)}")
    return lines


def plot_team_mpc_paths(team, caption):
    """Every UAV's flown path (flown.csv) in its own colour with its re-plan points, red rings
    where a step flew a fallback (squares: the plan did not reach the UAV); the targets' true
    tracks (flown.csv), filled where the team observed them, named with the observers."""
    fig, ax = plt.subplots(figsize=(7.0, 6.6))
    colours = _uav_colours(team)
    lengths = {u[TeamUav.NAME]: u.get(TeamUav.PATH_LENGTH_M)
               for u in team.summary()[TeamSummary.UAVS]}
    t_end, n_steps, n_fallback, n_lost = 0.0, 0, 0, 0
    for name, od in team.members():
        flown, log, c = od.csv("flown.csv"), od.csv("mpc_log.csv"), colours[name]
        label = f"{name}: flown (re-planned)"
        if _is_number(lengths.get(name)):
            label += f", {lengths[name]:.0f} m"
        _draw_flown(ax, flown, label, color=c, ls="-", lw=2.0, zorder=4)
        _draw_start(ax, flown, color=c, label=None)
        # where each re-plan started, and the steps this UAV flew no new plan
        n = np.interp(log["t_s"], flown["t_s"], flown["north_m"])
        e = np.interp(log["t_s"], flown["t_s"], flown["east_m"])
        ax.plot(e, n, "o", color=c, ms=3.5, ls="none", zorder=5)
        rows, lost = team.fallback_steps(name, od)
        fn = np.interp(rows["t_s"], flown["t_s"], flown["north_m"])
        fe = np.interp(rows["t_s"], flown["t_s"], flown["east_m"])
        ax.plot(fe[~lost], fn[~lost], "o", mfc="none", mec="red", ms=9, mew=1.4, ls="none",
                zorder=6)
        ax.plot(fe[lost], fn[lost], "s", mfc="none", mec="red", ms=9, mew=1.4, ls="none",
                zorder=6)
        if len(rows) <= 12:  # the step of each
            for step, n_f, e_f in zip(rows["step"], fn, fe):
                ax.annotate(f"{name} step {int(step)}", (e_f, n_f), xytext=(6, -10),
                            textcoords="offset points", color="red", fontsize=7, zorder=7)
        t_end = max(t_end, float(flown["t_s"].iloc[-1]))
        n_steps = max(n_steps, len(log))
        n_fallback += int((~lost).sum())
        n_lost += int(lost.sum())
    ax.plot([], [], marker="*", color="white", mec="black", mew=0.6, ms=14, ls="none",
            label="start (in the UAV's colour)")
    ax.plot([], [], "o", color="0.4", ms=3.5, ls="none",
            label=f"re-plan points ({n_steps} steps, in the UAV's colour)")
    if n_fallback:
        ax.plot([], [], "o", mfc="none", mec="red", ms=9, mew=1.4, ls="none",
                label=f"step flew a fallback ({n_fallback})")
    if n_lost:
        ax.plot([], [], "s", mfc="none", mec="red", ms=9, mew=1.4, ls="none",
                label=f"plan did not reach the UAV, flew its previous one ({n_lost})")
    first = team.first()
    flown0 = first.csv("flown.csv")
    tracks = {str(tg[Target.NAME]): _flown_track(first, str(tg[Target.NAME]), flown0)
              for tg in team.targets()}
    _draw_targets(ax, team, t_end, observed_by=team.observed_by(), tracks=tracks)
    _draw_zones(ax, team, t_end, ends="farthest UAV ends")
    _path_axes(ax)
    every = _mpc_settings(first).get(Mpc.REPLAN_EVERY_S)
    flight = f"{t_end:g} s flight" + (f", re-planned every {every:g} s" if _is_number(every) else "")
    wind = _wind_text(first.summary())
    notes = (_team_note(team) + _team_fallback_note(team)
             + [flight + (f"; {wind}" if wind else ""), "squares at the ends: where the flights end"])
    ax.get_legend().set_title("\n".join(notes), prop={"size": 8})  # below: the starts stay clear
    _title(fig, team, caption or "Team flight: every UAV's flown path, re-planned online")
    return fig


def plot_team_mpc_separation(team, caption):
    """Distance between each pair of UAVs along the flight (flown.csv, row by row), separation_m
    as a line, the steps where a UAV flew a fallback marked."""
    marks = {}
    for name, od in team.members():
        rows, lost = team.fallback_steps(name, od)
        for t, step, fallback, was_lost in zip(rows["t_s"], rows["step"], rows["fallback"], lost):
            what = "plan lost" if was_lost else str(fallback).replace("_", " ")
            marks.setdefault(float(t), []).append(f"{name} step {int(step)}: {what}")
    return plot_team_separation(team, caption or "Distance between the UAVs along the flight",
                                sorted((t, "; ".join(texts)) for t, texts in marks.items()))


def plot_team_mpc_uncertainty(team, caption):
    """The team's uncertainty of each target along the flight (every UAV's flown.csv holds it;
    the first one's is drawn), beside what the first team plan expected."""
    labels = {name: f"{name} ({'observed by ' + ', '.join(by) if by else 'not observed'})"
              for name, by in team.observed_by().items()}
    return plot_mpc_uncertainty(team.first(), caption or (
        f"Team ({len(team.members())} UAVs): information uncertainty of each target along the "
        "flight"), labels)


PLOTTERS = {
    "field": plot_field,
    "path": plot_path,
    "path_vs_sim": plot_path_vs_sim,
    "inputs": plot_inputs,
    "states": plot_states,
    "uncertainty": plot_uncertainty,
    "distance": plot_distance,
    "mpc_path": plot_mpc_path,
    "mpc_distance": plot_mpc_distance,
    "mpc_solve": plot_mpc_solve,
    "mpc_uncertainty": plot_mpc_uncertainty,
    "team_paths": plot_team_paths,
    "team_uncertainty": plot_team_uncertainty,
    "team_separation": plot_team_separation,
    "team_mpc_paths": plot_team_mpc_paths,
    "team_mpc_separation": plot_team_mpc_separation,
    "team_mpc_uncertainty": plot_team_mpc_uncertainty,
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
            od = open_output_dir(os.path.relpath(out_dir))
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


def is_mpc_dir(od):
    """Output of `iceplan mpc` (any of its own files present) rather than of `solve`."""
    return any(od.has(f) for f in ("flown.csv", "mpc_log.csv", "plans.csv", "open_loop.csv"))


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
        od = open_output_dir(d)
        if not os.path.isdir(d):
            errors.append(f"{d}: not a directory")
            continue
        these = list(kinds)
        if not explicit:
            if isinstance(od, TeamDir):
                try:
                    these = od.default_kinds()
                except InputError as exc:
                    errors.append(str(exc))
                    continue
            elif is_mpc_dir(od):
                these = list(MPC_KINDS)
                try:
                    objective = od.summary().get(Summary.OBJECTIVE)
                except InputError as exc:
                    errors.append(str(exc))
                    continue
                if objective != "uncertainty":
                    these.remove("mpc_uncertainty")
                    print(f"{d}: objective is {objective}, not uncertainty: "
                          "mpc_uncertainty plot skipped")
            else:
                these = list(SOLVE_KINDS)
                if not od.has("route.csv"):
                    these.remove("field")
                    print(f"{d}: no route.csv (no route start): field plot skipped")
                if not od.has("uncertainty.csv"):
                    these.remove("uncertainty")
                    print(f"{d}: no uncertainty.csv (objective is not uncertainty): "
                          "uncertainty plot skipped")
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
