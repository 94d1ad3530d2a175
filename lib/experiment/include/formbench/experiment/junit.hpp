#pragma once
// JUnit XML, the test report CI systems read (GitLab's test reports, Jenkins' junit step,
// GitHub's test-reporter actions): one <testsuites> holding one <testsuite> of <testcase>s, each
// passing or carrying one <failure>. The subset written is the one tests/ci/junit.xsd states;
// `formbench compare --junit` and `formbench claims --junit` (junit_reports.hpp) fill it.
// No times or timestamps: the same results give the same file.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace formbench {

struct JUnitFailure {
  std::string message;  ///< one line: what failed, with the values (the message attribute)
  std::string type;     ///< a short category (the type attribute)
  std::string details;  ///< free text, the element's content (may be empty)
};

struct JUnitCase {
  std::string classname, name;
  std::optional<JUnitFailure> failure;  ///< absent: the case passed
};

struct JUnitSuite {
  std::string name;
  std::vector<JUnitCase> cases;
  int failures() const;
};

/// The whole document, UTF-8, ending in a newline.
std::string junit_to_xml(const JUnitSuite& suite);

/// `text` as XML character data (& < > escaped; a CR as &#13; so it survives parsing).
std::string xml_escape_text(std::string_view text);
/// `text` as the inside of a double-quoted attribute: also " ' and TAB, LF, CR as references,
/// which attribute-value normalisation would otherwise turn into spaces.
std::string xml_escape_attribute(std::string_view text);
// Both replace what XML 1.0 cannot carry at all, not even as a reference (the control
// characters other than TAB, LF, CR; U+FFFE, U+FFFF; bytes that are not UTF-8), by U+FFFD.

}  // namespace formbench
