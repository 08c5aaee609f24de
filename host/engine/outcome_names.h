#pragma once
// Stable names for outcomes and events: the strings outputs and docs use.
#include "kernels/integrate/events.h"
#include "kernels/propagate.h"

namespace eglider {

const char* outcome_name(Outcome outcome);
const char* event_kind_name(EventKind kind);

}  // namespace eglider
