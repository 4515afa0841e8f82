// The door to toml++: shapes that would drive its recursion past the stack are refused
// with their position before it parses; everything a scenario writes goes through.
#include <formsim/scenarios/output_targets.hpp>
#include <formsim/scenarios/toml_parse.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace formsim::scenarios {
namespace {

std::string dotted(std::size_t parts) {
  std::string key = "a";
  for (std::size_t i = 1; i < parts; ++i) key += ".a";
  return key;
}

// The message and position toml++ would give for `text`, or "" when it parses.
std::string refusal(const std::string& text, toml::source_position* where = nullptr) {
  try {
    parseToml(text, "shape.toml");
  } catch (const toml::parse_error& error) {
    if (where) *where = error.source().begin;
    return std::string(error.description());
  }
  return {};
}

TEST(TomlParse, ADottedKeyOfTheLimitParsesAndOneMorePartIsRefusedWhereItGoesOver) {
  EXPECT_EQ(refusal(dotted(kMaxKeyParts) + " = 1\n"), "");
  toml::source_position where{};
  EXPECT_NE(refusal("x = 1\n" + dotted(kMaxKeyParts + 1) + " = 1\n", &where).find("a dotted key of more than 64 parts"),
            std::string::npos);
  EXPECT_EQ(where.line, 2u);
  EXPECT_EQ(where.column, 2 * kMaxKeyParts);  // the 64th dot
  EXPECT_NE(refusal("[" + dotted(100) + "]\n").find("dotted key"), std::string::npos);
  EXPECT_NE(refusal("t = { " + dotted(100) + " = 1 }\n").find("dotted key"), std::string::npos);
  // The 50,000-part key of the report: refused, not a stack overflow.
  EXPECT_NE(refusal(dotted(50000) + " = 1\n").find("dotted key"), std::string::npos);
}

TEST(TomlParse, DotsInStringsNumbersAndCommentsAreNotKeyParts) {
  const std::string many = std::string(200, '.');
  EXPECT_EQ(refusal("s = \"" + many + "\"\nl = '" + many + "'\nm = \"\"\"\n" + many + "\n\"\"\"\n# " + many + "\n"), "");
  std::string numbers = "x = [";
  for (int i = 0; i < 200; ++i) numbers += "1.5, ";
  EXPECT_EQ(refusal(numbers + "]\nt = 1979-05-27T07:32:00.999Z\n"), "");
  // Quoted parts are parts all the same.
  std::string quoted = "\"a\"";
  for (int i = 0; i < 70; ++i) quoted += ".\"a\"";
  EXPECT_NE(refusal(quoted + " = 1\n").find("dotted key"), std::string::npos);
}

TEST(TomlParse, NestingBeyondTheLimitIsRefusedAndWithinItParses) {
  const auto nested = [](std::size_t depth) {
    return "x = " + std::string(depth, '[') + std::string(depth, ']') + "\n";
  };
  EXPECT_EQ(refusal(nested(kMaxNesting)), "");
  EXPECT_NE(refusal(nested(kMaxNesting + 1)).find("nested deeper than 32"), std::string::npos);
  EXPECT_NE(refusal(nested(100000)).find("nested deeper"), std::string::npos);
  std::string tables = "x = ";
  for (int i = 0; i < 40; ++i) tables += "{a = ";
  EXPECT_NE(refusal(tables + "1" + std::string(40, '}') + "\n").find("nested deeper"), std::string::npos);
}

TEST(TomlParse, SyntaxErrorsStillComeFromToml) {
  toml::source_position where{};
  EXPECT_FALSE(refusal("a = \n", &where).empty());
  EXPECT_EQ(where.line, 1u);
}

TEST(OutputTargets, AnOutputIsNeverAnInputAnotherOutputOrAFolderFormsimDidNotWrite) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("formsim-targets-" + std::to_string(::getpid()));
  fs::create_directories(dir / "src");
  std::ofstream(dir / "in.toml") << "x = 1\n";
  const std::vector<std::string> inputs{(dir / "in.toml").string()};
  EXPECT_EQ(checkOutputTargets({{dir / "out.mp4", "--video", false, true}}, inputs), "");
  EXPECT_NE(checkOutputTargets({{dir / "in.toml", "--video", false, true}}, inputs).find("an input of the run"),
            std::string::npos);
  EXPECT_NE(checkOutputTargets({{dir, "--frames", true, true}}, inputs).find("holds"), std::string::npos);
  EXPECT_NE(checkOutputTargets({{dir / "src", "--frames", true, true}}, {}).find("not a frames folder formsim wrote"),
            std::string::npos);
  std::ofstream(dir / "src" / std::string(kFramesMarker)) << "";
  EXPECT_EQ(checkOutputTargets({{dir / "src", "--frames", true, true}}, {}), "");
  EXPECT_NE(checkOutputTargets({{dir / "f", "--frames", true, false}, {dir / "f" / "v.mp4", "--video", false, false}}, {})
                .find("holds --video"),
            std::string::npos);
  EXPECT_NE(checkOutputTargets({{dir / "a.mp4", "--video", false, false}, {dir / "a.mp4", "--out", false, false}}, {})
                .find("is also --out"),
            std::string::npos);
  EXPECT_NE(checkOutputTargets({{"/dev/null", "--video", false, true}}, {}).find("a character device"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace formsim::scenarios
