#pragma once
// The one door from text to a toml++ tree. toml++'s parser recurses on nesting and on the
// parts of a dotted key, so a small hostile file (a key of 50,000 parts in 100 kB) can
// exhaust the stack before it reports anything. Every file and string formsim parses is
// first scanned here for what drives that recursion, and refused with its position when
// it goes past what any scenario needs.

#include <cstddef>
#include <string_view>

#include <toml++/toml.h>

namespace formsim::scenarios {

/// More parts than this in one dotted key (`a.b.c` has three) is refused.
inline constexpr std::size_t kMaxKeyParts = 64;
/// Arrays and inline tables nested deeper than this are refused.
inline constexpr std::size_t kMaxNesting = 32;

/// toml::parse, after the scan above. Throws toml::parse_error, located in `source`, for a
/// syntax error or a key or nesting beyond the bounds, so callers handle both alike.
toml::table parseToml(std::string_view text, std::string_view source = {});

}  // namespace formsim::scenarios
