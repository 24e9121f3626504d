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


OBJECTS = (Summary, Horizon, Start, Target, Wind, Planner, Mpc)


def names(obj):
    """The key names of one of OBJECTS."""
    return [v for k, v in vars(obj).items() if k.isupper() and k != "PATH"]
