#include "skateproof/io/junit.hpp"

#include <sstream>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"

namespace skateproof::io {
namespace {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

}  // namespace

std::string junit_xml(const std::string& suite, const std::string& classname,
                      const std::vector<JUnitCase>& cases) {
  int failures = 0, errors = 0, skipped = 0;
  double total = 0;
  for (const auto& c : cases) {
    failures += c.code == 1;
    errors += c.code == 2;
    skipped += c.code == 3;
    total += c.seconds;
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites>\n<testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << cases.size()
    << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" skipped=\"" << skipped
    << "\" time=\"" << nearest(total, 6) << "\">\n";
  for (const auto& c : cases) {
    x << "  <testcase classname=\"" << xml_escape(classname) << "\" name=\"" << xml_escape(c.name)
      << "\" time=\"" << nearest(c.seconds, 6) << "\"";
    const std::string m = xml_escape(c.message);
    std::string props;
    if (!c.properties.empty()) {
      props = "<properties>";
      for (const auto& [name, value] : c.properties)
        props +=
            "<property name=\"" + xml_escape(name) + "\" value=\"" + xml_escape(value) + "\"/>";
      props += "</properties>";
    }
    if (c.code == 0) {
      x << ">" << props << "<system-out>" << m << "</system-out></testcase>\n";
    } else {
      const char* tag = c.code == 1 ? "failure" : c.code == 2 ? "error" : "skipped";
      x << ">" << (props.empty() ? "" : "\n    " + props) << "\n    <" << tag << " message=\"" << m
        << "\"/>\n  </testcase>\n";
    }
  }
  x << "</testsuite>\n</testsuites>\n";
  return x.str();
}

void write_junit(const std::string& path, const std::string& suite, const std::string& classname,
                 const std::vector<JUnitCase>& cases) {
  write_file_atomic(path, junit_xml(suite, classname, cases));
}

}  // namespace skateproof::io
