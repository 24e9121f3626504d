// The exit codes of the iceplan command, in one place: the CLI returns them, and batch reads
// them back from the runs it starts. 74 and 70 follow BSD's sysexits.h (EX_IOERR, EX_SOFTWARE),
// so that a pipeline can tell a full disk or a bug from bad input and from a failed solve.
#pragma once

namespace iceplan {

inline constexpr int kExitSolved = 0;          // optimal or acceptable (or: nothing to solve)
inline constexpr int kExitBadInput = 2;        // the message names file, key and expectation
inline constexpr int kExitSolverFailed = 3;    // outputs still written; summary.json says why
inline constexpr int kExitInternalError = 70;  // a bug in iceplan: please report the message
inline constexpr int kExitOutputFailed = 74;   // an output could not be written (disk, rights)
inline constexpr int kExitInterrupted = 130;   // 128 + SIGINT, as shells report it

}  // namespace iceplan
