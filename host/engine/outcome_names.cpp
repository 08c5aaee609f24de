#include "host/engine/outcome_names.h"

namespace eglider {

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kImpact:
      return "impact";
    case Outcome::kEscape:
      return "escape";
    case Outcome::kNonFinite:
      return "nonfinite";
    case Outcome::kStepUnderflow:
      return "step_underflow";
    case Outcome::kStepLimit:
      return "step_limit";
    case Outcome::kLeftField:
      return "left_field";
  }
  return "unknown";
}

const char* event_kind_name(EventKind kind) {
  switch (kind) {
    case EventKind::kImpact:
      return "impact";
    case EventKind::kEscape:
      return "escape";
    case EventKind::kNonFinite:
      return "nonfinite";
    case EventKind::kLeftField:
      return "left_field";
  }
  return "unknown";
}

}  // namespace eglider
