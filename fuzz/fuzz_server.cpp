// fuzz_server: what the server decides from a request's bytes, without
// sockets or httplib: the first byte (mod 8) picks the piece, the rest is
// its input.
//
//   0  route_for(path): only exact names are routes (routes.hpp); checked
//      against the rules of the header and the methods each route allows.
//   1  form fields: lines "name=value", each given to set_option as a
//      multipart text field (every eighth input as lettering).
//   2  a JSON request: parsed as the API parses a body, then every member
//      but "text" given to set_option as lettering options are.
//   3  declared_image_size against the decoder: an image the decoder takes
//      must have declared exactly the size it decodes to, since the server
//      refuses large images by the declared size before decoding them.
//   4  an upload: form fields as in 1 up to an empty line, then the image,
//      through digitize_upload with small limits, then every file of the
//      result is made (the API makes most when first asked for).
//   5  lettering: JSON options as in 2 on the first line, then the text,
//      through digitize_text with small limits (in the default font: a
//      family name is looked up by fontconfig, which would dominate the
//      run), then every file of the result is made.
//   6  re-sewing a kept design (POST /api/designs/<id>/sew): a byte picks
//      one of three designs digitized once (a grey ring with a bar, two
//      colours, lettering), the rest is the JSON request (edits and
//      options) given to resew; then every file of the result is made.
//   7  the mouse tool (GET /api/designs/<id>/point): a byte picks the
//      design, then x and y as two doubles (8 bytes each, host order; the
//      API takes any finite number) for point_answer.
//
// Legitimate outcomes: ApiError with a status the headers name (400 for a
// bad option or input, 413 over a limit, 422 nothing to digitize); for the
// JSON body, parse_json_request's ApiError 400. Anything else is a finding
// (fuzz_support.hpp), ApiError 503 included: the time limit is far above
// libFuzzer's -timeout.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "api_error.hpp"
#include "assets.hpp"
#include "design_store.hpp"
#include "digitize_job.hpp"
#include "fuzz_support.hpp"
#include "point_query.hpp"
#include "raster/image_io.hpp"
#include "raster/image_size.hpp"
#include "request_options.hpp"
#include "routes.hpp"

using namespace satinflow;
using namespace satinflow::server;

namespace {

// Calls f(); false when it threw an ApiError of one of the statuses a
// request may legitimately get.
template <class F>
bool answered(F&& f) {
    try {
        f();
        return true;
    } catch (const ApiError& e) {
        FUZZ_CHECK(e.status() == 400 || e.status() == 413 || e.status() == 422);
        FUZZ_CHECK(std::string_view(e.what()).size() > 0);
        return false;
    }
}

bool is_lower_hex(std::string_view s) {
    for (char c : s)
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
    return true;
}

void fuzz_route(std::string_view path) {
    const Route r = route_for(path);
    const bool odd = path.find("..") != std::string_view::npos || path.find('\\') != std::string_view::npos ||
                     path.find('\0') != std::string_view::npos || path.find("//") != std::string_view::npos ||
                     (path.size() > 1 && path.back() == '/');
    if (odd) FUZZ_CHECK(r.kind == RouteKind::none);
    switch (r.kind) {
        case RouteKind::none: break;
        case RouteKind::page: FUZZ_CHECK(path == "/" && find_asset(r.asset)); break;
        case RouteKind::asset: FUZZ_CHECK(path == "/assets/" + r.asset && find_asset(r.asset)); break;
        case RouteKind::health: FUZZ_CHECK(path == "/api/health"); break;
        case RouteKind::digitize: FUZZ_CHECK(path == "/api/digitize"); break;
        case RouteKind::design_file:
            FUZZ_CHECK(r.id.size() == design_id_length && is_lower_hex(r.id));
            FUZZ_CHECK(design_file_index(r.file) >= 0);
            FUZZ_CHECK(path == "/api/designs/" + r.id + "/" + r.file);
            break;
        default:
            // The other routes: a design's own path with a valid id, or a
            // fixed name under /api/.
            if (!r.id.empty()) {
                FUZZ_CHECK(r.id.size() == design_id_length && is_lower_hex(r.id));
                FUZZ_CHECK(path.starts_with("/api/designs/" + r.id + "/"));
                FUZZ_CHECK(path.find('/', ("/api/designs/" + r.id + "/").size()) == std::string_view::npos);
            } else {
                FUZZ_CHECK(path.starts_with("/api/") && path.find('/', 5) == std::string_view::npos);
            }
            break;
    }
    for (std::string_view m : {"GET", "HEAD", "POST", "PUT", "DELETE", "get", ""}) {
        const bool allowed = r.allows(m);
        if (r.kind == RouteKind::none) FUZZ_CHECK(!allowed);
        if (allowed) FUZZ_CHECK(r.allow_header().find(m) != std::string::npos);
    }
}

// Form fields, one "name=value" a line (no '=': the name alone, value empty).
void set_form_fields(RequestOptions& o, std::string_view lines, bool lettering) {
    while (!lines.empty()) {
        const size_t end = lines.find('\n');
        const std::string_view line = lines.substr(0, end);
        lines = end == std::string_view::npos ? std::string_view() : lines.substr(end + 1);
        const size_t eq = line.find('=');
        set_option(o, line.substr(0, eq), eq == std::string_view::npos ? std::string_view() : line.substr(eq + 1),
                   lettering);
    }
}

// The body as the API parses it: ApiError 400 is its refusal.
bool parse_body(std::string_view body, nlohmann::json& j) {
    try {
        j = parse_json_request(body);
    } catch (const ApiError& e) {
        FUZZ_CHECK(e.status() == 400);
        return false;
    }
    return true;
}

void set_json_fields(RequestOptions& o, const nlohmann::json& j) {
    for (const auto& [key, value] : j.items())
        if (key != "text") set_option(o, key, value, true);
}

JobLimits small_limits() {
    JobLimits l;
    l.max_pixels = fuzz::max_pixels;
    l.max_text_chars = 40;
    l.timeout_s = 3600;
    l.threads = 1;
    return l;
}

void fuzz_declared_size(std::string_view bytes) {
    const std::optional<ImageSize> declared = declared_image_size(bytes);
    LoadOptions load;
    load.max_pixels = fuzz::max_pixels;
    Image image;
    if (!fuzz::accepted([&] {
            image = decode_image(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), load);
        }))
        return;
    FUZZ_CHECK(declared.has_value());
    FUZZ_CHECK(declared->width == uint64_t(image.width) && declared->height == uint64_t(image.height));
}

// A P5 image with a ring and a bar (one grey layer), or a P6 image with a
// red and a blue shape; 48 x 40 pixels.
std::string kept_image(bool colours) {
    const int w = 48, h = 40;
    std::string out = (colours ? "P6 " : "P5 ") + std::to_string(w) + " " + std::to_string(h) + " 255\n";
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double d2 = (x - 18.0) * (x - 18.0) + (y - 20.0) * (y - 20.0);
            const bool ring = d2 <= 15.0 * 15.0 && d2 >= 7.0 * 7.0, bar = x >= 36 && x <= 43 && y >= 4 && y <= 35;
            if (!colours) {
                out += char(ring || bar ? 0 : 255);
            } else {
                const char* rgb = ring ? "\xc8\x14\x14" : bar ? "\x14\x14\xc8" : "\xff\xff\xff";
                out.append(rgb, 3);
            }
        }
    return out;
}

// The designs the server keeps for modes 6 and 7, made once.
const StoredDesign& kept_design(unsigned which) {
    static const std::shared_ptr<StoredDesign> designs[3] = {
        digitize_upload(kept_image(false), "ring.pgm", {}, small_limits(), Clock::now()).kept,
        digitize_upload(kept_image(true), "colours.ppm", {}, small_limits(), Clock::now()).kept,
        digitize_text("Hq", {}, small_limits(), Clock::now()).kept,
    };
    return *designs[which % 3];
}

// Every file of a kept design: made on request, none may fail.
void make_files(const StoredDesign& d) {
    for (size_t i = 0; i < design_file_kinds.size(); ++i) FUZZ_CHECK(!d.file(i).empty());
}

void fuzz_resew(std::string_view rest) {
    if (rest.empty()) return;
    nlohmann::json j;
    if (!parse_body(rest.substr(1), j) || !j.is_object()) return;
    JobResult r;
    if (!answered([&] { r = resew(kept_design(static_cast<unsigned char>(rest[0])), j, small_limits(), Clock::now()); }))
        return;
    FUZZ_CHECK(r.kept != nullptr);
    make_files(*r.kept);
}

void fuzz_point(std::string_view rest) {
    if (rest.size() < 17) return;
    double x = 0, y = 0;
    std::memcpy(&x, rest.data() + 1, 8);
    std::memcpy(&y, rest.data() + 9, 8);
    if (!std::isfinite(x) || !std::isfinite(y)) return;  // the API answers 400
    point_answer(kept_design(static_cast<unsigned char>(rest[0])), {x, y}).dump();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1) return 0;
    const int mode = data[0] % 8;
    const bool lettering = data[0] / 8 % 8 == 7;
    const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
    RequestOptions o;
    switch (mode) {
        case 0: fuzz_route(rest); break;
        case 1: answered([&] { set_form_fields(o, rest, lettering); }); break;
        case 2: {
            nlohmann::json j;
            if (parse_body(rest, j) && j.is_object()) answered([&] { set_json_fields(o, j); });
            break;
        }
        case 3: fuzz_declared_size(rest); break;
        case 4: {
            const size_t blank = rest.find("\n\n");
            const std::string_view fields = blank == std::string_view::npos ? std::string_view() : rest.substr(0, blank);
            const std::string image(blank == std::string_view::npos ? rest : rest.substr(blank + 2));
            if (!answered([&] { set_form_fields(o, fields, false); })) break;
            answered([&] { make_files(*digitize_upload(image, "upload.png", o, small_limits(), Clock::now()).kept); });
            break;
        }
        case 5: {
            const size_t newline = rest.find('\n');
            const std::string text(newline == std::string_view::npos ? rest : rest.substr(newline + 1));
            nlohmann::json j = nlohmann::json::object();
            if (newline != std::string_view::npos && newline > 0 && !(parse_body(rest.substr(0, newline), j) && j.is_object()))
                break;
            if (!answered([&] { set_json_fields(o, j); })) break;
            o.font = RequestOptions{}.font;
            answered([&] { make_files(*digitize_text(text, o, small_limits(), Clock::now()).kept); });
            break;
        }
        case 6: fuzz_resew(rest); break;
        case 7: fuzz_point(rest); break;
    }
    return 0;
}
