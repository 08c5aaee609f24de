#pragma once
// Reads one synthetic model's JSON parameters: rejects unknown names (with a suggestion), checks
// types and ranges, fills defaults and records what was used, in the order read.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernels/physics/vec3.h"

namespace eglider {

// A closed or open interval; infinite ends mean "any finite number".
struct ValueRange {
  double low;
  double high;
  bool low_open = false;
  bool high_open = false;
};

class ModelParameters {
 public:
  // Throws InputError when `parameters` is neither null nor an object, or names a parameter not
  // in `known`.
  ModelParameters(std::string model, const nlohmann::json& parameters,
                  const std::vector<std::string>& known);

  double number(const std::string& name, double fallback, const ValueRange& range);
  int integer(const std::string& name, int fallback, int low, int high);
  Vec3 vector3(const std::string& name, Vec3 fallback);
  Mat3 matrix3(const std::string& name, const Mat3& fallback);
  std::string choice(const std::string& name, const std::string& fallback,
                     const std::vector<std::string>& options);

  // For parameters that only some variants of a model use: refuses them when given.
  void refuse_if_given(const std::string& name, const std::string& reason) const;

  // "parameter 'X' of model 'M': <problem>", for checks that involve several parameters.
  [[noreturn]] void fail(const std::string& name, const std::string& problem) const;

  const nlohmann::ordered_json& resolved() const { return resolved_; }

 private:
  const nlohmann::json* find(const std::string& name) const;
  double finite_number(const std::string& name, const nlohmann::json& value) const;

  std::string model_;
  nlohmann::json parameters_;
  nlohmann::ordered_json resolved_ = nlohmann::ordered_json::object();
};

}  // namespace eglider
