#pragma once
// One cell of the grader's CSV, safe to open in a spreadsheet.
#include <string>

namespace sheen {

// RFC 4180: a cell with a comma, quote, CR or LF is quoted, its quotes
// doubled. OWASP's CSV injection rule: a cell starting with '=', '+', '-',
// '@', a tab or a carriage return (which a spreadsheet may evaluate as a
// formula) gets a single quote in front and is quoted, so it reads as text.
// The grader's own cells (scores, statuses) never start so; a folder name can.
std::string csv_cell(const std::string& text);

}  // namespace sheen
