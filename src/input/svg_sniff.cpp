// Telling SVG from other input by its first bytes: the XML prolog skipped
// up to the root element, or, for text, "<svg" in its first 4 KiB.
#include <string_view>

#include "satinflow/svg.hpp"

namespace satinflow {
namespace {

constexpr size_t kTextHead = 4096;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Whether `s` starts with the tag of an <svg> element.
bool opens_svg(std::string_view s) {
    return s.starts_with("<svg") && (s.size() == 4 || is_space(s[4]) || s[4] == '>' || s[4] == '/');
}

// Just past the first `close` at or after `at`; npos when there is none.
size_t past(std::string_view s, size_t at, std::string_view close) {
    const size_t end = s.find(close, at);
    return end == std::string_view::npos ? end : end + close.size();
}

// Just past the doctype starting at `at`, its internal subset and quoted
// strings included; npos when it does not end in `s`.
size_t past_doctype(std::string_view s, size_t at) {
    char quote = 0;
    int depth = 0;
    for (size_t i = at; i < s.size(); ++i) {
        const char c = s[i];
        if (quote) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '[') {
            ++depth;
        } else if (c == ']') {
            --depth;
        } else if (c == '>' && depth <= 0) {
            return i + 1;
        }
    }
    return std::string_view::npos;
}

// Whether the first element after the prolog (byte order mark, whitespace,
// XML declaration and processing instructions, comments, doctype) is <svg>.
bool svg_after_prolog(std::string_view s) {
    size_t i = s.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    while (i < s.size()) {
        const std::string_view rest = s.substr(i);
        if (is_space(s[i])) ++i;
        else if (rest.starts_with("<?")) i = past(s, i + 2, "?>");
        else if (rest.starts_with("<!--")) i = past(s, i + 4, "-->");
        else if (rest.starts_with("<!DOCTYPE")) i = past_doctype(s, i);
        else return opens_svg(rest);
    }
    return false;
}

// Whether the first 4 KiB are text (no control characters but whitespace)
// with an <svg> tag in them.
bool svg_in_text(std::string_view s) {
    s = s.substr(0, kTextHead);
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if ((u < 0x20 && !is_space(c)) || u == 0x7f) return false;
    }
    for (size_t at = s.find("<svg"); at != std::string_view::npos; at = s.find("<svg", at + 1))
        if (opens_svg(s.substr(at))) return true;
    return false;
}

}  // namespace

bool is_svg_data(std::string_view head) { return svg_after_prolog(head) || svg_in_text(head); }

}  // namespace satinflow
