#include "fields/synthetic/model_parameters.h"

#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "host/base/did_you_mean.h"
#include "host/base/errors.h"

namespace eglider {
namespace {

std::string describe(const ValueRange& range) {
  const bool low_finite = std::isfinite(range.low), high_finite = std::isfinite(range.high);
  if (!low_finite && !high_finite)
    return "a finite number";
  if (!high_finite)
    return fmt::format("a number {} {}", range.low_open ? ">" : ">=", range.low);
  if (!low_finite)
    return fmt::format("a number {} {}", range.high_open ? "<" : "<=", range.high);
  return fmt::format("a number in {}{}, {}{}", range.low_open ? "(" : "[", range.low, range.high,
                     range.high_open ? ")" : "]");
}

bool contains(const ValueRange& range, double v) {
  const bool above = range.low_open ? v > range.low : v >= range.low;
  const bool below = range.high_open ? v < range.high : v <= range.high;
  return above && below;
}

}  // namespace

ModelParameters::ModelParameters(std::string model, const nlohmann::json& parameters,
                                 const std::vector<std::string>& known)
    : model_(std::move(model)),
      parameters_(parameters.is_null() ? nlohmann::json::object() : parameters) {
  if (!parameters_.is_object()) {
    throw InputError(
        fmt::format("parameters of synthetic model '{}' must be a JSON object (got {})", model_,
                    parameters_.dump()));
  }
  const std::vector<std::string_view> valid(known.begin(), known.end());
  for (const auto& item : parameters_.items()) {
    bool found = false;
    for (const std::string& k : known)
      found = found || k == item.key();
    if (!found)
      fail(item.key(), "unknown; " + suggest_name(item.key(), valid, "parameters"));
  }
}

void ModelParameters::fail(const std::string& name, const std::string& problem) const {
  throw InputError(fmt::format("parameter '{}' of model '{}': {}", name, model_, problem));
}

const nlohmann::json* ModelParameters::find(const std::string& name) const {
  const auto it = parameters_.find(name);
  return it == parameters_.end() ? nullptr : &*it;
}

double ModelParameters::finite_number(const std::string& name, const nlohmann::json& value) const {
  if (!value.is_number())
    fail(name, fmt::format("must be a number (got {})", value.dump()));
  const double v = value.get<double>();
  if (!std::isfinite(v))
    fail(name, fmt::format("must be finite (got {})", v));
  return v;
}

double ModelParameters::number(const std::string& name, double fallback, const ValueRange& range) {
  const nlohmann::json* given = find(name);
  const double v = given ? finite_number(name, *given) : fallback;
  if (!contains(range, v))
    fail(name, fmt::format("must be {} (got {})", describe(range), v));
  resolved_[name] = v;
  return v;
}

int ModelParameters::integer(const std::string& name, int fallback, int low, int high) {
  const nlohmann::json* given = find(name);
  int v = fallback;
  if (given) {
    const double d = finite_number(name, *given);
    if (d != std::floor(d) || d < low || d > high) {
      fail(name, fmt::format("must be an integer in [{}, {}] (got {})", low, high, given->dump()));
    }
    v = static_cast<int>(d);
  }
  resolved_[name] = v;
  return v;
}

Vec3 ModelParameters::vector3(const std::string& name, Vec3 fallback) {
  const nlohmann::json* given = find(name);
  Vec3 v = fallback;
  if (given) {
    if (!given->is_array() || given->size() != 3) {
      fail(name, fmt::format("must be an array of 3 numbers (got {})", given->dump()));
    }
    v = {finite_number(name, (*given)[0]), finite_number(name, (*given)[1]),
         finite_number(name, (*given)[2])};
  }
  resolved_[name] = {v.x, v.y, v.z};
  return v;
}

Mat3 ModelParameters::matrix3(const std::string& name, const Mat3& fallback) {
  const nlohmann::json* given = find(name);
  Mat3 m = fallback;
  if (given) {
    const auto bad = [&] {
      fail(name, fmt::format("must be 3 rows of 3 numbers (got {})", given->dump()));
    };
    if (!given->is_array() || given->size() != 3)
      bad();
    for (int i = 0; i < 3; ++i) {
      const nlohmann::json& row = (*given)[i];
      if (!row.is_array() || row.size() != 3)
        bad();
      for (int j = 0; j < 3; ++j)
        m.m[i][j] = finite_number(name, row[j]);
    }
  }
  resolved_[name] = nlohmann::ordered_json::array();
  for (const auto& row : m.m)
    resolved_[name].push_back({row[0], row[1], row[2]});
  return m;
}

std::string ModelParameters::choice(const std::string& name, const std::string& fallback,
                                    const std::vector<std::string>& options) {
  const nlohmann::json* given = find(name);
  std::string v = fallback;
  if (given) {
    if (!given->is_string())
      fail(name, fmt::format("must be a string (got {})", given->dump()));
    v = given->get<std::string>();
  }
  bool valid = false;
  for (const std::string& o : options)
    valid = valid || o == v;
  if (!valid) {
    const std::vector<std::string_view> names(options.begin(), options.end());
    fail(name, fmt::format("'{}' is not valid; {}", v, suggest_name(v, names, "values")));
  }
  resolved_[name] = v;
  return v;
}

void ModelParameters::refuse_if_given(const std::string& name, const std::string& reason) const {
  if (find(name))
    fail(name, reason);
}

}  // namespace eglider
