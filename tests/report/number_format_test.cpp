// Tick labels and single numbers written compactly, one notation per axis.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "analysis/report/plot/number_format.h"

namespace eglider::plot {
namespace {

using Labels = std::vector<std::string>;

TEST_CASE("floating-point noise never reaches a tick label") {
  CHECK(format_tick_labels({0.0, 0.1 + 0.2, 0.6000000000000001}) == Labels{"0", "0.3", "0.6"});
  CHECK(format_tick_labels({-1.0, -0.5, 0.0, 0.5, 1.0}) == Labels{"-1", "-0.5", "0", "0.5", "1"});
  CHECK(format_tick_labels({0.25, 0.5, 0.75}) == Labels{"0.25", "0.5", "0.75"});
  CHECK(format_tick_labels({-0.0}) == Labels{"0"});
  CHECK(format_tick_labels({-300.0, -200.0, -100.0, 0.0}) == Labels{"-300", "-200", "-100", "0"});
}

TEST_CASE("small and large ticks use compact scientific notation") {
  CHECK(format_tick_labels({0.0, 2e-6, 4e-6, 6e-6}) == Labels{"0", "2e-6", "4e-6", "6e-6"});
  CHECK(format_tick_labels({0.0, 1e5, 2e5}) == Labels{"0", "1e5", "2e5"});
  CHECK(format_tick_labels({1.5e5, 2.5e5, 3.5e5}) == Labels{"1.5e5", "2.5e5", "3.5e5"});
  CHECK(format_tick_labels({-5e-4, 0.0, 5e-4}) == Labels{"-5e-4", "0", "5e-4"});
}

TEST_CASE("tick labels stay fixed down to the thousandths") {
  CHECK(format_tick_labels({0.0, 0.0005, 0.001, 0.0015}) ==
        Labels{"0", "0.0005", "0.001", "0.0015"});
  CHECK(format_tick_labels({99000.0, 99500.0}) == Labels{"99000", "99500"});
}

TEST_CASE("single numbers keep a few significant digits") {
  CHECK(format_number(0.1 + 0.2) == "0.3");
  CHECK(format_number(42.0) == "42");
  CHECK(format_number(-0.5) == "-0.5");
  CHECK(format_number(9.996) == "10");
  CHECK(format_number(1.234e-5) == "1.23e-5");
  CHECK(format_number(123456.0) == "1.23e5");
  CHECK(format_number(3.14159, 5) == "3.1416");
  CHECK(format_number(0.0) == "0");
}

}  // namespace
}  // namespace eglider::plot
