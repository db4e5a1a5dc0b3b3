// The options of a digitize request: the command line's option names
// (without the dashes, '-' or '_' between words: width_mm, T, s, underlay,
// ...) with the same ranges, from multipart text fields or JSON members. An
// unknown name or a value out of range is ApiError 400.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "preview/preview.hpp"
#include "satinflow/digitize.hpp"
#include "satinflow/sew.hpp"
#include "satinflow/text.hpp"

namespace satinflow::server {

struct RequestOptions {
    DigitizeOptions digitize;
    StitchOptions stitch;
    PreviewOptions preview;
    std::string font = TextOptions{}.font;  // lettering only
    std::string name;                       // download file names; empty: from the upload or "text"
    bool px_per_mm_given = false;           // lettering: else text_px_per_mm
};

// Sets the option `name` from a form field's text.
void set_option(RequestOptions& options, std::string_view name, std::string_view value, bool lettering);
// Sets the option `name` from a JSON member: a number, a boolean or a
// string as the option takes (a string holding a number is taken too).
void set_option(RequestOptions& options, std::string_view name, const nlohmann::json& value, bool lettering);

// Sets a stitch, preview or name option from a JSON member, for re-sewing
// a kept design (POST /api/designs/<id>/sew); any other option is 400.
void set_sewing_option(RequestOptions& options, std::string_view name, const nlohmann::json& value);

// A request body as JSON: anything nlohmann's parser refuses (bad syntax,
// a number beyond a double such as 1e400, bad UTF-8) is ApiError 400.
nlohmann::json parse_json_request(std::string_view body);

// The accepted option names, in the order of docs/server-api.md.
std::vector<std::string> option_names();

}  // namespace satinflow::server
