// The shell every report page shares: head (title + the page's own style) and
// tail (the check script, then the end of the document). The check script
// counts what was drawn (not what was meant to be) and writes it as JSON into
// a hidden <pre id="sinew-check">, which scripts/check_page.py reads in
// headless Chromium; each page supplies the JavaScript that fills `out`.
#pragma once

#include <string>

namespace sinew::report::detail {

/// "<!DOCTYPE html>...<title>title</title>\n" + style + "</head><body>\n".
std::string pageHead(const std::string& title, const char* style);

/// The check script around `count_js` (statements that fill the object `out`;
/// `kinds` is declared for them), then "</body></html>\n".
std::string pageTail(const char* count_js);

}  // namespace sinew::report::detail
