#pragma once
// Which interpolation an analysis samples a gridded field with (docs/interpolation.md). The
// analyses differentiate U: by default they use tricubic-phi, whose gradient and Hessian are
// those of the interpolated potential itself, unless the campaign names a scheme; a command's
// --interpolation overrides both.
#include <optional>
#include <string>

#include "host/model/campaign_settings.h"

namespace eglider {

// The settings with field.interpolation resolved for an analysis: the command's --interpolation,
// else the campaign's key, else tricubic-phi. InputError when `override` is given for a campaign
// without a gridded field.
CampaignSettings with_analysis_interpolation(CampaignSettings settings,
                                             std::optional<FieldInterpolationChoice> override);

// The name of the scheme, as the campaign key spells it.
std::string interpolation_name(FieldInterpolationChoice choice);

}  // namespace eglider
