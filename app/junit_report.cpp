#include "junit_report.hpp"

namespace formsim::app {

std::string xmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += "\xEF\xBF\xBD";
        } else {
          out += c;
        }
    }
  }
  return out;
}

namespace {

struct Counts {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  void add(JUnitCase::Outcome outcome) {
    ++tests;
    failures += outcome == JUnitCase::Outcome::kFailure;
    errors += outcome == JUnitCase::Outcome::kError;
    skipped += outcome == JUnitCase::Outcome::kSkipped;
  }
  std::string attributes() const {
    return " tests=\"" + std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
           std::to_string(errors) + "\" skipped=\"" + std::to_string(skipped) + "\"";
  }
};

}  // namespace

std::string junitXml(std::string_view name, const std::vector<JUnitSuite>& suites) {
  Counts total;
  std::string body;
  for (const JUnitSuite& suite : suites) {
    Counts counts;
    std::string cases;
    for (const JUnitCase& c : suite.cases) {
      counts.add(c.outcome);
      cases += "    <testcase name=\"" + xmlEscape(c.name) + "\" classname=\"" + xmlEscape(c.classname) + "\"";
      if (!c.file.empty()) cases += " file=\"" + xmlEscape(c.file) + "\"";
      cases += ">\n";
      const std::string message = " message=\"" + xmlEscape(c.message) + "\"";
      switch (c.outcome) {
        case JUnitCase::Outcome::kPass: break;
        case JUnitCase::Outcome::kFailure:
          cases += "      <failure" + message + " type=\"expectation\">" + xmlEscape(c.message) + "</failure>\n";
          break;
        case JUnitCase::Outcome::kError:
          cases += "      <error" + message + " type=\"run\">" + xmlEscape(c.message) + "</error>\n";
          break;
        case JUnitCase::Outcome::kSkipped: cases += "      <skipped" + message + "/>\n"; break;
      }
      if (!c.output.empty()) cases += "      <system-out>" + xmlEscape(c.output) + "</system-out>\n";
      cases += "    </testcase>\n";
    }
    total.tests += counts.tests;
    total.failures += counts.failures;
    total.errors += counts.errors;
    total.skipped += counts.skipped;
    body += "  <testsuite name=\"" + xmlEscape(suite.name) + "\"" + counts.attributes();
    if (!suite.file.empty()) body += " file=\"" + xmlEscape(suite.file) + "\"";
    body += ">\n" + cases + "  </testsuite>\n";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"" + xmlEscape(name) + "\"" +
         total.attributes() + ">\n" + body + "</testsuites>\n";
}

}  // namespace formsim::app
