#pragma once
/// JUnit XML, as CI systems read it: one testsuite, one testcase per checked item.
#include <string>
#include <utility>
#include <vector>

namespace skateproof::io {

struct JUnitCase {
  std::string name;
  int code = 0;         // DESIGN.md exit codes: 0 pass, 1 failure, 2 error (bad input), 3 skipped
  std::string message;  // one line
  double seconds = 0;
  /// <properties> of the testcase (name, value), e.g. check's kappa_eps5_upper.
  std::vector<std::pair<std::string, std::string>> properties;
};

std::string junit_xml(const std::string& suite, const std::string& classname,
                      const std::vector<JUnitCase>& cases);

/// Writes junit_xml(...) to path atomically; throws InputError on failure.
void write_junit(const std::string& path, const std::string& suite, const std::string& classname,
                 const std::vector<JUnitCase>& cases);

}  // namespace skateproof::io
