// ctest sees each TEST_CASE through catch_discover_tests, which passes names through CMake lists: a
// name with a square bracket silently merges the tests after it into one entry that runs nothing and
// passed (this happened: a name ending in "(0, 1]" turned 110 tests into 18), and a semicolon splits
// a name in two entries that match no test. A name starting with "--" is taken for an option.
#include <catch2/catch.hpp>

#include <string>

TEST_CASE("every test name is safe for ctest discovery", "[meta]") {
  const auto& tests = Catch::getRegistryHub().getTestCaseRegistry().getAllTests();
  REQUIRE(tests.size() > 50);
  for (const auto& t : tests) {
    INFO(t.name);
    CHECK(t.name.find_first_of("[];") == std::string::npos);
    CHECK(t.name.rfind("--", 0) != 0);
  }
}
