#pragma once
// JUnit XML, the test report format GitLab, Jenkins and GitHub's test
// reporters read: one <testcase> per scene (sheen check) or per task and
// scene (sheen grade), a <failure> with the metrics, and the paths of the
// pictures as [[ATTACHMENT|path]] lines in <system-out> (the convention of
// GitLab's test reports and Jenkins' JUnit Attachments plugin).
// docs/deploy.md, "JUnit XML"; the schema it keeps: tests/report/junit.xsd.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sheen {

struct JunitFailure {
  std::string type;     // "FAIL", "compile-error", ...
  std::string message;  // one line
  std::string text;     // the details (metrics, a compile log)
};

struct JunitCase {
  std::string classname;  // "check.tasks", "grade.alice.task2"
  std::string name;       // the scene
  double seconds = 0.0;
  std::optional<JunitFailure> failure;
  std::string output;                             // <system-out> text ("" none)
  std::vector<std::filesystem::path> attachments;  // pictures a reader shows
};

struct JunitSuite {
  std::string name;
  std::vector<JunitCase> cases;
};

// The whole document: <testsuites> with tests/failures/errors/skipped/time
// counted over every suite, each <testsuite> likewise. All text is made
// valid XML 1.0 (xml_text).
std::string junit_xml(const std::string& name, const std::vector<JunitSuite>& suites);

// `text` as XML 1.0 character data or an attribute value: invalid UTF-8
// replaced by U+FFFD, control characters removed (plain_text, and the
// non-characters U+FFFE/U+FFFF XML forbids; XML 1.0 section 2.2, "Char"),
// and & < > " ' escaped (section 2.4, as html_escape does).
std::string xml_text(const std::string& text);

// write_text_file of junit_xml: atomic (util/atomic_file.h).
void write_junit_file(const std::filesystem::path& file, const std::string& name,
                      const std::vector<JunitSuite>& suites);

}  // namespace sheen
