#pragma once
// Two checks that SVG markup is well-formed XML: xmllint, when the system has it, and a minimal
// checker of our own that always runs (balanced tags, quoted attributes, known entities).
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace eglider::testing {

constexpr const char* kXmllint = "/usr/bin/xmllint";

inline bool have_xmllint() {
  return std::filesystem::exists(kXmllint);
}

// xmllint's verdict on the markup: "" when well-formed, else its messages.
inline std::string xmllint_errors(const std::string& markup) {
  TempDir dir("eglider-plot-xml");
  const std::string document = dir.file("figure.svg");
  const std::string messages = dir.file("xmllint.txt");
  std::ofstream(document) << markup;
  const std::string command =
      std::string(kXmllint) + " --noout '" + document + "' 2> '" + messages + "'";
  if (std::system(command.c_str()) == 0) {
    return "";
  }
  std::ifstream in(messages);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.empty() ? "xmllint failed" : text;
}

// "" when every element closes in order, attribute values are quoted, and every '&' starts a
// predefined or numeric entity; else what went wrong first.
inline std::string tag_balance_errors(const std::string& markup) {
  std::vector<std::string> open;
  const auto entity_ok = [&](std::size_t at) {
    for (const char* entity : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;", "&#"}) {
      if (markup.compare(at, std::string(entity).size(), entity) == 0) {
        return true;
      }
    }
    return false;
  };
  std::size_t at = 0;
  while (at < markup.size()) {
    if (markup[at] == '&' && !entity_ok(at)) {
      return "bare '&' at " + std::to_string(at);
    }
    if (markup[at] != '<') {
      ++at;
      continue;
    }
    if (markup.compare(at, 4, "<!--") == 0 || markup.compare(at, 2, "<?") == 0) {
      const std::size_t end = markup.find(markup[at + 1] == '!' ? "-->" : "?>", at);
      if (end == std::string::npos) {
        return "unterminated comment or declaration";
      }
      at = end + 2;
      continue;
    }
    const bool closing = markup.compare(at, 2, "</") == 0;
    std::size_t name_end = at + (closing ? 2 : 1);
    while (name_end < markup.size() &&
           (std::isalnum(static_cast<unsigned char>(markup[name_end])) || markup[name_end] == '-' ||
            markup[name_end] == ':')) {
      ++name_end;
    }
    const std::string name =
        markup.substr(at + (closing ? 2 : 1), name_end - at - (closing ? 2 : 1));
    if (name.empty()) {
      return "a '<' that starts no tag at " + std::to_string(at);
    }
    // The end of the tag, skipping quoted attribute values (which may hold '>').
    std::size_t end = name_end;
    char quote = 0;
    for (; end < markup.size(); ++end) {
      const char c = markup[end];
      if (quote) {
        if (c == '<') {
          return "'<' inside an attribute of <" + name + ">";
        }
        quote = c == quote ? 0 : quote;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      } else if (c == '=' && end + 1 < markup.size() && markup[end + 1] != '"' &&
                 markup[end + 1] != '\'') {
        return "unquoted attribute in <" + name + ">";
      }
    }
    if (end == markup.size()) {
      return "unterminated tag <" + name + ">";
    }
    if (closing) {
      if (open.empty() || open.back() != name) {
        return "</" + name + "> closes " + (open.empty() ? "nothing" : "<" + open.back() + ">");
      }
      open.pop_back();
    } else if (markup[end - 1] != '/') {
      open.push_back(name);
    }
    at = end + 1;
  }
  return open.empty() ? "" : "<" + open.back() + "> never closes";
}

}  // namespace eglider::testing
