#include <catch2/catch.hpp>
#include "scalar/interval.hpp"
TEST_CASE("self test", "[interval]") { REQUIRE(skateproof::rounding_self_test()); }
