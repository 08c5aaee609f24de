#pragma once
// Stable names for trajectory outcomes, events and sample outcomes: the strings every output
// and the docs use, one table each.
#include "host/base/choice_table.h"
#include "kernels/engine/sample_result.h"
#include "kernels/integrate/events.h"
#include "kernels/propagate.h"

namespace eglider {

inline constexpr ChoiceTable<Outcome, 7> kOutcomeNames{{{"completed", Outcome::kCompleted},
                                                        {"impact", Outcome::kImpact},
                                                        {"escape", Outcome::kEscape},
                                                        {"nonfinite", Outcome::kNonFinite},
                                                        {"step_underflow", Outcome::kStepUnderflow},
                                                        {"step_limit", Outcome::kStepLimit},
                                                        {"left_field", Outcome::kLeftField}}};

inline constexpr ChoiceTable<EventKind, 4> kEventKindNames{{{"impact", EventKind::kImpact},
                                                            {"escape", EventKind::kEscape},
                                                            {"nonfinite", EventKind::kNonFinite},
                                                            {"left_field", EventKind::kLeftField}}};

// In code order: index k of the table is outcome code k (the results file's `names` attribute).
inline constexpr ChoiceTable<SampleOutcome, kSampleOutcomeCount> kSampleOutcomeNames{
    {{"held", SampleOutcome::kHeld},
     {"lost_hold", SampleOutcome::kLostHold},
     {"impact", SampleOutcome::kImpact},
     {"escape", SampleOutcome::kEscape},
     {"left_field", SampleOutcome::kLeftField},
     {"nonfinite", SampleOutcome::kNonFinite},
     {"integrator_failure", SampleOutcome::kIntegratorFailure}}};

// The names are string literals, so the views are null-terminated.
inline const char* outcome_name(Outcome outcome) {
  return choice_name(kOutcomeNames, outcome).data();
}
inline const char* event_kind_name(EventKind kind) {
  return choice_name(kEventKindNames, kind).data();
}
inline const char* sample_outcome_name(SampleOutcome outcome) {
  return choice_name(kSampleOutcomeNames, outcome).data();
}

}  // namespace eglider
