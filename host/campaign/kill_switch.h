#pragma once
// For the kill tests only (tests/scale): EGLIDER_TEST_KILL_AT=POINT:CHUNK makes the process
// SIGKILL itself at that commit point of that chunk of the file, POINT one of before_commit,
// during_commit, after_commit. Unset (always, outside the tests), no hook.
#include <functional>

#include "host/campaign/streamed_run.h"

namespace eglider {

std::function<void(CommitPoint, long long chunk)> kill_switch_from_environment();

}  // namespace eglider
