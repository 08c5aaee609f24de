#pragma once
// The spelling of every enumerated campaign key: one table per enum, read by the loader and
// written back by campaign_to_json, so that both always agree.
#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "host/model/campaign_settings.h"

namespace eglider {

template <class Enum>
struct Choice {
  std::string_view name;
  Enum value;
};

template <class Enum, std::size_t N>
using ChoiceTable = std::array<Choice<Enum>, N>;

inline constexpr ChoiceTable<BackendChoice, 3> kBackendChoices{
    {{"auto", BackendChoice::kAuto}, {"gpu", BackendChoice::kGpu}, {"cpu", BackendChoice::kCpu}}};
inline constexpr ChoiceTable<OrbitModelChoice, 2> kOrbitModelChoices{
    {{"cw", OrbitModelChoice::kCw}, {"full", OrbitModelChoice::kFull}}};
inline constexpr ChoiceTable<SrpChoice, 2> kSrpChoices{
    {{"none", SrpChoice::kNone}, {"cannonball", SrpChoice::kCannonball}}};
inline constexpr ChoiceTable<ShadowChoice, 3> kShadowChoices{
    {{"none", ShadowChoice::kNone},
     {"cylindrical", ShadowChoice::kCylindrical},
     {"conical", ShadowChoice::kConical}}};
inline constexpr ChoiceTable<FieldSourceChoice, 4> kFieldSourceChoices{
    {{"none", FieldSourceChoice::kNone},
     {"uniform", FieldSourceChoice::kUniform},
     {"file", FieldSourceChoice::kFile},
     {"synthetic", FieldSourceChoice::kSynthetic}}};
inline constexpr ChoiceTable<OutsidePolicyChoice, 2> kOutsidePolicyChoices{
    {{"zero", OutsidePolicyChoice::kZero}, {"error", OutsidePolicyChoice::kError}}};
inline constexpr ChoiceTable<SyntheticGridChoice, 2> kSyntheticGridChoices{
    {{"study", SyntheticGridChoice::kStudy}, {"full", SyntheticGridChoice::kFull}}};
inline constexpr ChoiceTable<IntegratorChoice, 2> kIntegratorChoices{
    {{"rk4", IntegratorChoice::kRk4}, {"dopri5", IntegratorChoice::kDopri5}}};

inline constexpr ChoiceTable<CampaignKind, 2> kCampaignKindChoices{
    {{"dispersion", CampaignKind::kDispersion}, {"basin", CampaignKind::kBasin}}};
inline constexpr ChoiceTable<BasinPlane, 3> kBasinPlaneChoices{
    {{"xy", BasinPlane::kXy}, {"xz", BasinPlane::kXz}, {"yz", BasinPlane::kYz}}};

template <class Enum, std::size_t N>
std::vector<std::string_view> choice_names(const ChoiceTable<Enum, N>& table) {
  std::vector<std::string_view> names;
  for (const auto& choice : table)
    names.push_back(choice.name);
  return names;
}

template <class Enum, std::size_t N>
std::string_view choice_name(const ChoiceTable<Enum, N>& table, Enum value) {
  for (const auto& choice : table) {
    if (choice.value == value)
      return choice.name;
  }
  return "?";
}

}  // namespace eglider
