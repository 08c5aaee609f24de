#pragma once
// CampaignSettings::dispersions (as parsed and resolved) -> the DispersionPlan POD that the CPU
// backend and the CUDA kernels draw from (kernels/dispersion/draw_sample.h).
#include <optional>
#include <string>
#include <string_view>

#include "host/model/campaign_settings.h"
#include "kernels/dispersion/dispersion_plan.h"

namespace eglider {

// Throws InputError, "FILE:LINE: dispersion[N]: ...", for a campaign the plan cannot hold (more
// than kMaxDispersions tables, more than kMaxListValues list numbers in all, latin_hypercube
// with sample_count outside [1, kMaxLatinHypercubeSamples]) or cannot draw (a truncated_normal
// whose [low, high] has no representable probability). `sample_count` is the stratum count of
// latin_hypercube entries: the number of samples the campaign runs.
DispersionPlan make_dispersion_plan(const CampaignSettings& settings, long long sample_count,
                                    unsigned long long seed);

// "initial.position" <-> DispersionTargetId::kInitialPosition, ..., the campaign file's names.
std::string dispersion_target_name(DispersionTargetId target);
std::optional<DispersionTargetId> dispersion_target_id(std::string_view name);
// "normal" <-> DistributionKind::kNormal, ...
std::optional<DistributionKind> distribution_kind(std::string_view name);

}  // namespace eglider
