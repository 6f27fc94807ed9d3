#include "report/junit.h"

#include <fmt/format.h>

#include "util/atomic_file.h"
#include "util/json_text.h"
#include "util/markup_escape.h"
#include "util/plain_text.h"

namespace sheen {
namespace {

// Invalid UTF-8 replaced by U+FFFD the way every JSON output does it
// (util/json_text.h): one rule for all of sheen's text outputs.
std::string valid_utf8(const std::string& text) {
  return nlohmann::json::parse(json_text(nlohmann::json(text))).get<std::string>();
}

// U+FFFE and U+FFFF (EF BF BE, EF BF BF) are not XML characters.
std::string without_noncharacters(const std::string& text) {
  std::string kept;
  kept.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i + 2 < text.size() && text.compare(i, 2, "\xef\xbf") == 0 &&
        (text[i + 2] == '\xbe' || text[i + 2] == '\xbf')) {
      i += 2;
      continue;
    }
    kept += text[i];
  }
  return kept;
}

struct Counts {
  std::size_t tests = 0;
  std::size_t failures = 0;
  double seconds = 0.0;
};

Counts count(const JunitSuite& suite) {
  Counts c;
  for (const auto& k : suite.cases) {
    ++c.tests;
    if (k.failure) ++c.failures;
    c.seconds += k.seconds;
  }
  return c;
}

std::string counts_attributes(const Counts& c) {
  return fmt::format("tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"0\" time=\"{:.3f}\"", c.tests, c.failures,
                     c.seconds);
}

std::string case_xml(const JunitCase& k) {
  std::string xml = fmt::format("    <testcase classname=\"{}\" name=\"{}\" time=\"{:.3f}\"", xml_text(k.classname),
                                xml_text(k.name), k.seconds);
  std::string output = k.output;
  for (const auto& file : k.attachments) output += "[[ATTACHMENT|" + file.string() + "]]\n";
  if (!k.failure && output.empty()) return xml + "/>\n";
  xml += ">\n";
  if (k.failure)
    xml += fmt::format("      <failure type=\"{}\" message=\"{}\">{}</failure>\n", xml_text(k.failure->type),
                       xml_text(k.failure->message), xml_text(k.failure->text));
  if (!output.empty()) xml += "      <system-out>" + xml_text(output) + "</system-out>\n";
  return xml + "    </testcase>\n";
}

}  // namespace

// The markup escapes are HTML's and XML's alike (XML 1.0 section 2.4;
// &#39; is a character reference in both).
std::string xml_text(const std::string& text) {
  return html_escape(without_noncharacters(plain_text(valid_utf8(text))));
}

std::string junit_xml(const std::string& name, const std::vector<JunitSuite>& suites) {
  Counts all;
  std::string body;
  for (const auto& suite : suites) {
    const Counts c = count(suite);
    all.tests += c.tests;
    all.failures += c.failures;
    all.seconds += c.seconds;
    body += fmt::format("  <testsuite name=\"{}\" {}>\n", xml_text(suite.name), counts_attributes(c));
    for (const auto& k : suite.cases) body += case_xml(k);
    body += "  </testsuite>\n";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" +
         fmt::format("<testsuites name=\"{}\" {}>\n", xml_text(name), counts_attributes(all)) + body +
         "</testsuites>\n";
}

void write_junit_file(const std::filesystem::path& file, const std::string& name,
                      const std::vector<JunitSuite>& suites) {
  write_text_file(file, junit_xml(name, suites));
}

}  // namespace sheen
