#include <formsim/scenarios/toml_parse.hpp>

#include <memory>
#include <string>

namespace formsim::scenarios {

namespace {

// A lexical pass, just enough TOML to know what is a string or a comment: the bounds
// count brackets and dots outside them. Anything it misreads is left to toml++, which
// reports real syntax errors itself; the scan only has to see every deep shape.
class ShapeScan {
 public:
  ShapeScan(std::string_view text, std::string_view source) : text_(text), source_(source) {}

  void run() {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '"' || c == '\'') {
        skipString(c);
        continue;  // a quoted key part keeps a dotted key going
      }
      if (c == '#') {
        while (at_ < text_.size() && text_[at_] != '\n') advance();
        continue;
      }
      if (c == '.') {
        if (++keyParts_ >= kMaxKeyParts) fail("a dotted key of more than " + std::to_string(kMaxKeyParts) + " parts");
      } else if (c == '[' || c == '{') {
        if (++depth_ > kMaxNesting) fail("arrays or tables nested deeper than " + std::to_string(kMaxNesting));
        keyParts_ = 0;
      } else if (c == ']' || c == '}') {
        if (depth_ > 0) --depth_;
        keyParts_ = 0;
      } else if (!isKeyCharacter(c)) {
        keyParts_ = 0;  // '=', ',', a newline: whatever was dotted has ended
      }
      advance();
    }
  }

 private:
  static bool isKeyCharacter(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == ' ' || c == '\t';
  }

  void advance() {
    if (text_[at_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++at_;
  }

  // Skips a basic or literal string, one-line or multi-line, escapes included.
  void skipString(char quote) {
    const bool multi = text_.substr(at_, 3) == std::string(3, quote);
    const std::size_t open = multi ? 3 : 1;
    for (std::size_t i = 0; i < open; ++i) advance();
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '\\' && quote == '"' && at_ + 1 < text_.size()) {
        advance();
        advance();
        continue;
      }
      if (!multi && c == '\n') return;  // unterminated: toml++ says so
      if (c == quote && (!multi || text_.substr(at_, 3) == std::string(3, quote))) {
        for (std::size_t i = 0; i < open; ++i) advance();
        return;
      }
      advance();
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    const toml::source_position where{static_cast<toml::source_index>(line_), static_cast<toml::source_index>(column_)};
    throw toml::parse_error((what + "; no scenario needs that much").c_str(), where,
                            source_.empty() ? nullptr : std::make_shared<const std::string>(source_));
  }

  std::string_view text_;
  std::string_view source_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
  std::size_t column_ = 1;
  std::size_t keyParts_ = 0;  // the dots of the dotted key being read
  std::size_t depth_ = 0;
};

}  // namespace

toml::table parseToml(std::string_view text, std::string_view source) {
  ShapeScan(text, source).run();
  return toml::parse(text, source);
}

}  // namespace formsim::scenarios
