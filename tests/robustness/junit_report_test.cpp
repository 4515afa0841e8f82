// JUnit XML is well formed and escaped (app/junit_report.cpp).
#include "junit_report.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace formsim::app {
namespace {

// A small well-formedness check: balanced tags, quoted attributes, known entities only,
// no raw '<' or '&' in text, and no control characters XML 1.0 forbids.
bool wellFormed(const std::string& xml, std::string& why) {
  std::vector<std::string> open;
  std::size_t i = xml.find("?>");
  if (xml.rfind("<?xml", 0) != 0 || i == std::string::npos) return why = "no XML declaration", false;
  i += 2;
  auto entityOk = [&](std::size_t at) {
    for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
      if (xml.compare(at, std::char_traits<char>::length(e), e) == 0) return true;
    return false;
  };
  while (i < xml.size()) {
    const char c = xml[i];
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r') return why = "control char", false;
    if (c == '&' && !entityOk(i)) return why = "bad entity at " + std::to_string(i), false;
    if (c != '<') {
      ++i;
      continue;
    }
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) return why = "unclosed tag", false;
    std::string tag = xml.substr(i + 1, end - i - 1);
    // Attribute values must be quoted and hold no '<'.
    int quotes = 0;
    for (char t : tag) quotes += t == '"';
    if (quotes % 2 != 0) return why = "unbalanced quotes in <" + tag + ">", false;
    if (tag.find('<') != std::string::npos) return why = "'<' inside a tag", false;
    const bool closing = tag[0] == '/', selfClosing = tag.back() == '/';
    const std::string name = tag.substr(closing ? 1 : 0, tag.find_first_of(" /", closing ? 1 : 0) - (closing ? 1 : 0));
    if (closing) {
      if (open.empty() || open.back() != name) return why = "mismatched </" + name + ">", false;
      open.pop_back();
    } else if (!selfClosing) {
      open.push_back(name);
    }
    i = end + 1;
  }
  if (!open.empty()) return why = "unclosed <" + open.back() + ">", false;
  return true;
}

TEST(JUnitReport, EscapesEverythingXmlCares) {
  EXPECT_EQ(xmlEscape("a<b & \"c\" 'd' >"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos; &gt;");
  EXPECT_EQ(xmlEscape(std::string("x\x01y")), "x\xEF\xBF\xBDy");
  EXPECT_EQ(xmlEscape("tab\tnew\nline"), "tab\tnew\nline");
}

TEST(JUnitReport, IsWellFormedAndCounts) {
  JUnitSuite suite;
  suite.name = "paper <case> & \"1\"";
  suite.file = "a&b.toml";
  suite.cases.push_back({"max <= 0.01 [seed 1]", "c", "f", JUnitCase::Outcome::kPass, "", "measured 0.004"});
  suite.cases.push_back({"x > y & z", "c", "f", JUnitCase::Outcome::kFailure, "margin -0.1 <bad>", "m"});
  suite.cases.push_back({"e", "c", "", JUnitCase::Outcome::kError, std::string("run\x02" "failed"), ""});
  suite.cases.push_back({"s", "c", "", JUnitCase::Outcome::kSkipped, "not judged", ""});
  const std::string xml = junitXml("formsim check", {suite, JUnitSuite{"empty", "", {}}});
  std::string why;
  EXPECT_TRUE(wellFormed(xml, why)) << why << "\n" << xml;
  EXPECT_NE(xml.find("<testsuites name=\"formsim check\" tests=\"4\" failures=\"1\" errors=\"1\" skipped=\"1\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<failure message=\"margin -0.1 &lt;bad&gt;\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<skipped message=\"not judged\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testsuite name=\"empty\" tests=\"0\""), std::string::npos) << xml;
  // The checker itself rejects broken documents.
  EXPECT_FALSE(wellFormed("<?xml version=\"1.0\"?>\n<a><b></a>", why));
  EXPECT_FALSE(wellFormed("<?xml version=\"1.0\"?>\n<a>x & y</a>", why));
}

}  // namespace
}  // namespace formsim::app
