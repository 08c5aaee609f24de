#include "host/campaign/kill_switch.h"

#include <csignal>
#include <cstdlib>
#include <string>

#include "host/base/choice_table.h"

namespace eglider {
namespace {

constexpr ChoiceTable<CommitPoint, 3> kCommitPointChoices{
    {{"before_commit", CommitPoint::kBeforeCommit},
     {"during_commit", CommitPoint::kDuringCommit},
     {"after_commit", CommitPoint::kAfterCommit}}};

}  // namespace

std::function<void(CommitPoint, long long chunk)> kill_switch_from_environment() {
  const char* setting = std::getenv("EGLIDER_TEST_KILL_AT");
  if (!setting)
    return {};
  const std::string text = setting;
  const size_t colon = text.find(':');
  const auto point = find_choice(kCommitPointChoices, text.substr(0, colon));
  if (!point || colon == std::string::npos)
    return {};
  const long long chunk = std::atoll(text.c_str() + colon + 1);
  return [point = *point, chunk](CommitPoint at, long long at_chunk) {
    if (at == point && at_chunk == chunk)
      std::raise(SIGKILL);
  };
}

}  // namespace eglider
