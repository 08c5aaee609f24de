#include "host/model/field_interpolation.h"

#include <fmt/format.h>

#include "host/base/errors.h"
#include "host/model/campaign_choices.h"

namespace eglider {

CampaignSettings with_analysis_interpolation(CampaignSettings settings,
                                             std::optional<FieldInterpolationChoice> override) {
  FieldSection& f = settings.field;
  const bool gridded =
      f.source == FieldSourceChoice::kFile || f.source == FieldSourceChoice::kSynthetic;
  if (override && !gridded) {
    throw InputError(
        fmt::format("--interpolation: only valid with a gridded field (field.source = \"file\" or "
                    "\"synthetic\"; {} has field.source = \"{}\")",
                    settings.source_path, choice_name(kFieldSourceChoices, f.source)));
  }
  if (override)
    f.interpolation = *override;
  else if (gridded && !f.interpolation_given)
    f.interpolation = FieldInterpolationChoice::kTricubicPhi;
  return settings;
}

std::string interpolation_name(FieldInterpolationChoice choice) {
  return std::string(choice_name(kFieldInterpolationChoices, choice));
}

}  // namespace eglider
