// The shared page shell (page.hpp).
#include "page.hpp"

namespace sinew::report::detail {

std::string pageHead(const std::string& title, const char* style) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + title + "</title>\n" + style +
         "</head><body>\n";
}

std::string pageTail(const char* count_js) {
  return std::string("<script>\n(function(){\n  var out = {}, kinds = {};\n") + count_js +
         "  var pre = document.createElement('pre');\n"
         "  pre.id = 'sinew-check'; pre.style.display = 'none';\n"
         "  pre.textContent = JSON.stringify(out);\n"
         "  document.body.appendChild(pre);\n"
         "})();\n</script>\n</body></html>\n";
}

}  // namespace sinew::report::detail
