#pragma once
// How a planner's call ended: one type for RRT-connect, the route and standing planners and HBF,
// so that a caller that composes them passes a status on instead of translating it.

namespace htamp {

enum class Status {
  Solved,         ///< a result that meets every constraint
  InvalidStart,   ///< the start violates a constraint
  InvalidGoal,    ///< the goal violates a constraint
  SolesDiffer,    ///< a standing trajectory's goal does not stand on the start's soles
  NoSolution,     ///< every option was tried (HBF: the search space and its samplers exhausted)
  RecheckFailed,  ///< the result failed its final check at the output resolution
  Stopped,        ///< the stop condition's deadline or iteration cap was reached
  Cancelled,      ///< the stop condition's cancel flag was set
};

inline const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::Solved: return "solved";
    case Status::InvalidStart: return "invalid_start";
    case Status::InvalidGoal: return "invalid_goal";
    case Status::SolesDiffer: return "soles_differ";
    case Status::NoSolution: return "no_solution";
    case Status::RecheckFailed: return "recheck_failed";
    case Status::Stopped: return "stopped";
    case Status::Cancelled: return "cancelled";
  }
  return "unknown";
}

}  // namespace htamp
