#pragma once
// Text a student's file can put into (a driver's log quotes `#error` lines and
// identifiers) made safe to show as plain text, e.g. Gradescope's "text"
// output format: nothing in it can move the cursor, clear a line, recolour or
// reorder what follows.
#include <string>
#include <string_view>

namespace sheen {

// `text` without control characters: C0 (U+0000-U+001F) but tab and line
// feed, DEL, C1 (U+0080-U+009F, in UTF-8 0xC2 0x80-0x9F), and the Unicode
// bidirectional embeddings, overrides and isolates (U+202A-U+202E,
// U+2066-U+2069; "Trojan Source", CVE-2021-42574). A carriage return goes
// too, so a CR LF line end becomes LF. Other bytes are kept as they are
// (invalid UTF-8 is json_text's to replace).
std::string plain_text(std::string_view text);

}  // namespace sheen
