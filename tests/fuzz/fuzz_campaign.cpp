// Fuzz target: the campaign loader on arbitrary TOML text. InputError is the loader's one way of
// refusing a campaign (FILE:LINE: KEY: ...); any other exception, a crash or a sanitizer report
// is a bug. The field file a campaign names is only resolved here, never opened.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "host/base/errors.h"
#include "host/model/campaign_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)eglider::parse_campaign_toml(text, "fuzz/campaign.toml");
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
