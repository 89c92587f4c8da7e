#include "assets/track_import/xml_text.h"

#include <algorithm>
#include <cctype>

namespace redline {
namespace {

void blank(std::string& text, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end && i < text.size(); ++i) {
    if (text[i] != '\n' && text[i] != '\r') text[i] = ' ';
  }
}

/// The offset just past the '>' closing a <!DOCTYPE that starts at `start`, or npos when it is
/// not closed (then the parser reports it). Quoted strings, comments and the [internal subset]
/// may hold '>' that do not close it.
std::size_t doctypeEnd(const std::string& text, std::size_t start) {
  int depth = 0;
  for (std::size_t i = start + 2; i < text.size(); ++i) {
    const char c = text[i];
    if (text.compare(i, 4, "<!--") == 0) {
      const std::size_t close = text.find("-->", i + 4);
      if (close == std::string::npos) return std::string::npos;
      i = close + 2;
    } else if (c == '"' || c == '\'') {
      const std::size_t close = text.find(c, i + 1);
      if (close == std::string::npos) return std::string::npos;
      i = close;
    } else if (c == '[') {
      ++depth;
    } else if (c == ']') {
      --depth;
    } else if (c == '>' && depth <= 0) {
      return i + 1;
    }
  }
  return std::string::npos;
}

bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == '.' || c == ':';
}

}  // namespace

std::string blankDoctypeAndEntities(std::string_view in) {
  std::string text(in);
  const std::size_t doctype = text.find("<!DOCTYPE");
  if (doctype != std::string::npos) {
    const std::size_t end = doctypeEnd(text, doctype);
    if (end != std::string::npos) blank(text, doctype, end);
  }
  // An entity name is short; a '&' not followed by name characters and ';' is left to the parser.
  constexpr std::size_t kMaxEntityName = 64;
  for (std::size_t i = text.find('&'); i != std::string::npos; i = text.find('&', i + 1)) {
    std::size_t j = i + 1;
    while (j < text.size() && j - i <= kMaxEntityName && isNameChar(text[j])) ++j;
    if (j == i + 1 || j >= text.size() || text[j] != ';') continue;
    const std::string_view name(text.data() + i + 1, j - i - 1);
    if (name == "amp" || name == "lt" || name == "gt" || name == "quot" || name == "apos") continue;
    blank(text, i, j + 1);
  }
  return text;
}

LineIndex::LineIndex(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') newlines_.push_back(i);
  }
}

int LineIndex::lineOf(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  const auto before = std::lower_bound(newlines_.begin(), newlines_.end(), static_cast<std::size_t>(offset));
  return static_cast<int>(before - newlines_.begin()) + 1;
}

}  // namespace redline
