"""The summary.json keys that scripts/figures.py and scripts/compare.py read, in one place.

iceplan writes them in src/output/summary_json.cpp (and mpc's own part in
src/mpc/mpc_writers.cpp); docs/outputs.md is the contract. Each class is one object of the
file: PATH says where it is ("" the top level, "targets[]" every entry of the targets list),
its other attributes are key names. `ctest -R summary_keys_are_written` checks every name
here against summary.json files that iceplan solve and iceplan mpc have just written.
"""

FILE = "summary.json"


class Summary:
    PATH = ""
    SCENARIO = "scenario"
    OBJECTIVE = "objective"
    HORIZON = "horizon"
    START = "start"
    TARGETS = "targets"
    WIND = "wind"
    PLANNER = "planner"
    OVERFLIGHT_RADIUS_M = "overflight_radius_m"
    RK4_MAX_POSITION_DEVIATION_M = "rk4_max_position_deviation_m"  # iceplan solve
    MPC = "mpc"  # iceplan mpc
    STEPS = "steps"  # iceplan mpc
    FAILURES = "failures"  # iceplan mpc
    ZONES = "zones"  # with zones in the scenario
    VESSEL = "vessel"  # with a vessel
    RECOVERY = "recovery"  # with a vessel and a recovery


class Horizon:
    PATH = "horizon"
    SEGMENTS = "segments"
    SEGMENT_LENGTH_S = "segment_length_s"


class Start:
    PATH = "start"
    NORTH_M = "north_m"
    EAST_M = "east_m"


class Target:
    PATH = "targets[]"
    NAME = "name"
    NORTH_M = "north_m"
    EAST_M = "east_m"
    DRIFT_NORTH_MPS = "drift_north_mps"
    DRIFT_EAST_MPS = "drift_east_mps"


class Zone:
    PATH = "zones[]"
    NAME = "name"
    KIND = "kind"  # "keep_out" or "keep_in"
    CENTRE = "centre"  # "fixed" or "vessel"
    NORTH_M = "north_m"  # centre at t = 0
    EAST_M = "east_m"
    RADIUS_M = "radius_m"
    MARGIN_M = "margin_m"
    DRIFT_NORTH_MPS = "drift_north_mps"
    DRIFT_EAST_MPS = "drift_east_mps"
    MIN_CLEARANCE_M = "min_clearance_m"
    VIOLATED = "violated"


class Vessel:
    PATH = "vessel"
    NORTH_M = "north_m"  # at t = 0
    EAST_M = "east_m"
    SPEED_MPS = "speed_mps"
    COURSE_RAD = "course_rad"  # clockwise from north


class Recovery:
    PATH = "recovery"
    RADIUS_M = "radius_m"
    NORTH_M = "north_m"  # the vessel at the end: the recovery point
    EAST_M = "east_m"
    FINAL_DISTANCE_M = "final_distance_m"  # null when not known


class Wind:
    PATH = "wind"
    NORTH_MPS = "north_mps"
    EAST_MPS = "east_mps"


class Planner:
    PATH = "planner"
    WIND = "wind"


class Mpc:
    PATH = "mpc"
    REPLAN_EVERY_S = "replan_every_s"
    TARGET_UPDATE_EVERY_S = "target_update_every_s"
    MAX_CPU_TIME_S = "max_cpu_time_s"


OBJECTS = (Summary, Horizon, Start, Target, Zone, Vessel, Recovery, Wind, Planner, Mpc)


def names(obj):
    """The key names of one of OBJECTS."""
    return [v for k, v in vars(obj).items() if k.isupper() and k != "PATH"]
