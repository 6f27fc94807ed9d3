#include "grade/leniency.h"

#include <cctype>
#include <map>
#include <regex>

namespace sheen {
namespace {

bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Comments replaced by spaces, newlines kept, so positions and line numbers
// are those of the original.
std::string blank_comments(const std::string& s) {
  std::string out = s;
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    if (out[i] == '/' && out[i + 1] == '/') {
      while (i < out.size() && out[i] != '\n') out[i++] = ' ';
    } else if (out[i] == '/' && out[i + 1] == '*') {
      std::size_t j = i;
      for (; j < out.size() && !(j > i + 1 && out[j - 1] == '*' && out[j] == '/'); ++j)
        if (out[j] != '\n') out[j] = ' ';
      if (j < out.size()) out[j] = ' ';
      i = j;
    }
  }
  return out;
}

struct WrittenVarying {
  std::string type;
  std::size_t declaration_end = 0;  // just after the declaration's ';'
};

bool is_written(const std::string& text, const std::string& name, std::size_t from) {
  // name, an optional swizzle or index, then = (not ==) or a compound
  // assignment; or ++/-- on either side.
  const std::regex assign("(^|[^\\w.])" + name +
                          "\\s*(\\[[^\\]]*\\]\\s*)?(\\.\\s*\\w+\\s*)?(=(?!=)|[-+*/]=|\\+\\+|--)");
  const std::regex pre("(\\+\\+|--)\\s*" + name + "\\b");
  const std::string rest = text.substr(from);
  return std::regex_search(rest, assign) || std::regex_search(rest, pre);
}

// Written, non-array varyings by name.
std::map<std::string, WrittenVarying> written_varyings(const std::string& text) {
  static const std::regex decl("\\bvarying\\s+(?:(?:lowp|mediump|highp)\\s+)?(\\w+)\\s+([^;]*);");
  std::map<std::string, WrittenVarying> found;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), decl); it != std::sregex_iterator(); ++it) {
    const std::size_t end = static_cast<std::size_t>(it->position(0) + it->length(0));
    const std::string names = (*it)[2].str();
    static const std::regex name_re("[^,]+");
    for (auto n = std::sregex_iterator(names.begin(), names.end(), name_re); n != std::sregex_iterator(); ++n) {
      static const std::regex plain("^\\s*(\\w+)\\s*$");
      std::smatch m;
      const std::string part = n->str();
      if (!std::regex_match(part, m, plain)) continue;  // an array or something unusual: leave it
      if (is_written(text, m[1].str(), end)) found[m[1].str()] = {(*it)[1].str(), end};
    }
  }
  return found;
}

std::string copy_name(const std::string& name) { return "sheen_" + name; }

ShaderPair versioned(ShaderPair pair, const std::string& version) {
  pair.vertex.text = with_version(pair.vertex.text, version);
  pair.fragment.text = with_version(pair.fragment.text, version);
  return pair;
}

void add_unique(std::vector<ShaderVariant>& variants, const std::string& leniency, const ShaderPair& pair) {
  for (const auto& v : variants)
    if (v.shaders.vertex.text == pair.vertex.text && v.shaders.fragment.text == pair.fragment.text) return;
  variants.push_back({leniency, pair});
}

}  // namespace

bool has_version_directive(const std::string& source) {
  static const std::regex version("(^|\\n)[ \\t]*#[ \\t]*version\\b");
  return std::regex_search(blank_comments(source), version);
}

std::string with_version(const std::string& source, const std::string& version) {
  if (has_version_directive(source)) return source;
  return "#version " + version + "\n" + source;
}

std::string copy_written_varyings(const std::string& fragment_source) {
  const std::string text = blank_comments(fragment_source);
  const auto written = written_varyings(text);
  static const std::regex main_re("\\bvoid\\s+main\\s*\\(\\s*(void\\s*)?\\)\\s*\\{");
  std::smatch main_match;
  if (written.empty() || !std::regex_search(text, main_match, main_re)) return fragment_source;
  const std::size_t body = static_cast<std::size_t>(main_match.position(0) + main_match.length(0));
  std::string copies;
  for (const auto& [name, v] : written) copies += " " + copy_name(name) + " = " + name + ";";

  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    for (const auto& [name, v] : written)
      if (v.declaration_end == i) out += " " + v.type + " " + copy_name(name) + ";";
    if (i == body) out += copies;
    if (!is_ident_char(text[i]) || (i > 0 && is_ident_char(text[i - 1]))) {
      out += text[i++];
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && is_ident_char(text[j])) ++j;
    const std::string word = text.substr(i, j - i);
    const auto it = written.find(word);
    const bool member = i > 0 && text[i - 1] == '.';
    out += (it != written.end() && i >= it->second.declaration_end && !member) ? copy_name(word) : word;
    i = j;
  }
  return out;
}

std::vector<ShaderVariant> shader_variants(const ShaderPair& original, bool strict) {
  std::vector<ShaderVariant> variants{{"none", original}};
  if (strict) return variants;
  ShaderPair copied = original;
  copied.fragment.text = copy_written_varyings(original.fragment.text);
  add_unique(variants, "version 120", versioned(original, "120"));
  add_unique(variants, "version 150 compatibility", versioned(original, "150 compatibility"));
  add_unique(variants, "varying copy", copied);
  add_unique(variants, "varying copy + version 120", versioned(copied, "120"));
  add_unique(variants, "varying copy + version 150 compatibility", versioned(copied, "150 compatibility"));
  return variants;
}

}  // namespace sheen
