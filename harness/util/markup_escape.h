#pragma once
// Text made safe inside HTML and XML markup: & < > " ' as character
// references (HTML 5, section 13.1.2.6; XML 1.0, section 2.4), so that a student's text in a
// report, a Gradescope output or a JUnit file is always text, never markup.
#include <string>
#include <string_view>

namespace sheen {

std::string html_escape(std::string_view text);

}  // namespace sheen
