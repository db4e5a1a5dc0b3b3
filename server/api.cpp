// The handlers: every request is routed by route_for before httplib looks
// at it (so 404 and 405 come from one table, and no path reaches the file
// system); POST /api/digitize and POST /api/designs/<id>/sew read their
// bodies through a counting reader (chunked and compressed bodies
// included), run the job and keep the result in the store.
#include "api.hpp"

#include <httplib.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <thread>

#include "api_error.hpp"
#include "assets.hpp"
#include "point_query.hpp"
#include "routes.hpp"
#include "satinflow/text.hpp"

namespace satinflow::server {

std::string default_message(int status) {
    switch (status) {
    case 400: return "bad request";
    case 404: return "no such path";
    case 405: return "method not allowed";
    case 408: return "request timeout";
    case 411: return "the request needs a Content-Length";
    case 413: return "request too large";
    case 414: return "request path too long";
    case 415: return "unsupported content type";
    case 416: return "bad range";
    case 417: return "expectation failed";
    case 422: return "cannot be digitized";
    case 500: return "internal error";
    case 503: return "service unavailable";
    default: return status >= 500 ? "server error" : "request error";
    }
}

namespace {

using httplib::Request;
using httplib::Response;

std::string dump(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

// One printable line of at most 300 characters.
std::string one_line(std::string_view s) {
    std::string out;
    for (char c : s) {
        if (out.size() == 300) {
            out += "...";
            break;
        }
        out += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
    }
    return out;
}

constexpr const char* json_type = "application/json; charset=utf-8";

void no_cache(Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Content-Type-Options", "nosniff");
}

void answer_json(Response& res, int status, const nlohmann::json& j) {
    res.status = status;
    no_cache(res);
    // With a charset httplib leaves the answer uncompressed: on loopback
    // its brotli costs far more time than the bytes it saves.
    res.set_content(dump(j) + "\n", json_type);
}

void answer_error(Response& res, int status, std::string_view message) {
    answer_json(res, status, {{"error", one_line(message)}});
}

// Whether the request came with a body that has not been read.
bool carries_body(const Request& req) {
    return req.has_header("Transfer-Encoding") ||
           (req.has_header("Content-Length") && req.get_header_value("Content-Length") != "0");
}

std::string lower(std::string s) {
    for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool is_json_type(const std::string& content_type) {
    const std::string t = lower(content_type);
    const std::string_view json = "application/json";
    if (t.rfind(json, 0) != 0) return false;
    return t.size() == json.size() || t[json.size()] == ';' || t[json.size()] == ' ';
}

// Bytes and part count of a body as it is read.
struct BodyLimit {
    size_t max_bytes;
    size_t bytes = 0;
    bool over = false;
    bool add(size_t n) {
        bytes += n;
        over = over || bytes > max_bytes;
        return !over;
    }
};

constexpr size_t max_parts = 64;

struct Part {
    std::string name, filename, content;
};

// A query parameter as a finite number.
double number_param(const Request& req, const char* name) {
    if (!req.has_param(name)) throw ApiError(400, std::string("missing the query parameter \"") + name + "\"");
    const std::string v = req.get_param_value(name);
    double x = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
    if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(x))
        throw ApiError(400, std::string("the query parameter \"") + name + "\" must be a finite number");
    return x;
}

// A JSON object read whole through the counting reader; `wrong_type` is
// the 415 message.
nlohmann::json read_json_body(const Request& req, const Response& res, const httplib::ContentReader& reader,
                              BodyLimit& limit, bool& body_read, const std::string& too_large,
                              const std::string& wrong_type) {
    std::string body;
    body_read = reader([&](const char* data, size_t n) {
        if (!limit.add(n)) return false;
        body.append(data, n);
        return true;
    });
    if (limit.over || res.status == 413) throw ApiError(413, too_large);
    if (!body_read) throw ApiError(400, "malformed request body");
    if (!is_json_type(req.get_header_value("Content-Type"))) throw ApiError(415, wrong_type);
    const nlohmann::json j = parse_json_request(body);
    if (!j.is_object()) throw ApiError(400, "the JSON request is not an object");
    return j;
}

// Runs `f`, turning what it throws into a JSON error answer (internal
// details only on standard error, under --log).
template <class F>
void guarded(Response& res, bool log, F&& f) {
    try {
        f();
    } catch (const ApiError& e) {
        answer_error(res, e.status(), e.what());
    } catch (const std::bad_alloc&) {
        answer_error(res, 500, "out of memory");
    } catch (const std::exception& e) {
        if (log) std::fprintf(stderr, "satinflow: internal error: %s\n", one_line(e.what()).c_str());
        answer_error(res, 500, "internal error");
    }
}

}  // namespace

void Api::answer_result(Response& res, JobResult result, Clock::time_point start) {
    const std::string id = store_.put(result.kept);
    nlohmann::json files = nlohmann::json::object();
    for (const DesignFileKind& k : design_file_kinds)
        files[std::string(k.key)] = "/api/designs/" + id + "/" + std::string(k.name);
    nlohmann::json answer = {{"id", id},
                             {"design", std::move(result.design)},
                             {"quality", std::move(result.quality)},
                             {"files", std::move(files)},
                             {"warnings", result.warnings}};
    answer["ms"] = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    answer_json(res, 200, answer);
}

std::shared_ptr<const StoredDesign> Api::kept(const std::string& id) {
    auto design = store_.get(id);
    if (!design)
        throw ApiError(404, "no design " + id + " (the server keeps the latest " +
                                std::to_string(options_.store_designs) + ")");
    return design;
}

// A file of a kept design, or the mouse tool's answer at a point.
void Api::answer_kept(const Route& route, const Request& req, Response& res) {
    guarded(res, options_.log, [&] {
        const auto design = kept(route.id);
        if (route.kind == RouteKind::point) {
            const Vec2 p{number_param(req, "x"), number_param(req, "y")};
            answer_json(res, 200, point_answer(*design, p));
            return;
        }
        const size_t i = size_t(design_file_index(route.file));
        const DesignFileKind& kind = design_file_kinds[i];
        const std::string& bytes = design->file(i);
        const bool picture = kind.content_type.starts_with("image/");
        res.status = 200;
        no_cache(res);
        res.set_header("Content-Security-Policy", "default-src 'none'; style-src 'unsafe-inline'; sandbox");
        res.set_header("Content-Disposition", std::string(picture ? "inline" : "attachment") + "; filename=\"" +
                                                  design->stem + std::string(kind.download_suffix) + "\"");
        res.set_content(bytes.data(), bytes.size(), std::string(kind.content_type));
    });
}

Api::Api(const ServerOptions& options, int workers)
    : options_(options),
      workers_(workers),
      store_(options.store_designs, options.store_mb << 20) {
    limits_.max_pixels = options.max_pixels;
    limits_.max_text_chars = options.max_text_chars;
    limits_.timeout_s = options.timeout_s;
    const int cores = std::max(1, int(std::thread::hardware_concurrency()));
    limits_.threads = std::max(1, cores / std::max(1, workers));
}

void Api::install(httplib::Server& http) {
    const size_t max_body = size_t(options_.max_upload_mb) << 20;
    const std::string too_large = "the request body is over the server's limit of " +
                                  std::to_string(options_.max_upload_mb) + " MiB (--max-upload-mb)";

    // GET and HEAD are answered here, and every path or method that is no
    // route; only POST /api/digitize goes on to its handler.
    http.set_pre_routing_handler([this](const Request& req, Response& res) {
        const Route route = route_for(req.path);
        if ((route.kind == RouteKind::digitize || route.kind == RouteKind::sew) && req.method == "POST")
            return httplib::Server::HandlerResponse::Unhandled;
        if (route.kind == RouteKind::none) {
            answer_error(res, 404, "no such path");
        } else if (!route.allows(req.method)) {
            res.set_header("Allow", route.allow_header());
            answer_error(res, 405, req.method + " is not allowed here (" + route.allow_header() + ")");
        } else if (route.kind == RouteKind::page || route.kind == RouteKind::asset) {
            const Asset* a = find_asset(route.asset);
            res.status = 200;
            res.set_header("Cache-Control", "no-cache");
            res.set_header("X-Content-Type-Options", "nosniff");
            res.set_header("Content-Security-Policy",
                           "default-src 'self'; script-src 'self' 'unsafe-inline'; style-src 'self' 'unsafe-inline'; "
                           "img-src 'self' data: blob:; connect-src 'self'; frame-ancestors 'none'");
            res.set_content(a->bytes.data(), a->bytes.size(), std::string(a->content_type));
        } else if (route.kind == RouteKind::health) {
            answer_json(res, 200,
                        {{"ok", true}, {"version", SATINFLOW_VERSION}, {"workers", workers_}, {"designs", store_.size()}});
        } else if (route.kind == RouteKind::fonts) {
            answer_json(res, 200, {{"fonts", font_families()}});
        } else {
            answer_kept(route, req, res);
        }
        // A body that was never read would be taken for the next request.
        if (carries_body(req)) res.set_header("Connection", "close");
        return httplib::Server::HandlerResponse::Handled;
    });

    http.Post("/api/digitize", [this, max_body, too_large](const Request& req, Response& res,
                                                           const httplib::ContentReader& reader) {
        const auto start = Clock::now();
        BodyLimit limit{max_body};
        bool body_read = false;
        guarded(res, options_.log, [&] {
            JobResult result;
            if (req.is_multipart_form_data()) {
                std::vector<Part> parts;
                bool too_many = false;
                body_read = reader(
                    [&](const httplib::MultipartFormData& f) {
                        if (parts.size() == max_parts) {
                            too_many = true;
                            return false;
                        }
                        parts.push_back({f.name, f.filename, {}});
                        return true;
                    },
                    [&](const char* data, size_t n) {
                        if (!limit.add(n)) return false;
                        parts.back().content.append(data, n);
                        return true;
                    });
                if (limit.over || res.status == 413) throw ApiError(413, too_large);
                if (too_many) throw ApiError(400, "more than " + std::to_string(max_parts) + " form fields");
                if (!body_read) throw ApiError(400, "malformed multipart/form-data body");
                RequestOptions options;
                const Part* file = nullptr;
                std::vector<std::string> seen;
                for (const Part& p : parts) {
                    if (std::find(seen.begin(), seen.end(), p.name) != seen.end())
                        throw ApiError(400, "the field \"" + one_line(p.name.substr(0, 40)) + "\" is given twice");
                    seen.push_back(p.name);
                    if (p.name == "file") file = &p;
                    else set_option(options, p.name, std::string_view(p.content), false);
                }
                if (!file) throw ApiError(400, "missing the field \"file\" (a PNG, PNM or SVG image)");
                if (file->content.empty()) throw ApiError(400, "file: the upload is empty");
                result = digitize_upload(file->content, file->filename, std::move(options), limits_, start);
            } else {
                const nlohmann::json j = read_json_body(
                    req, res, reader, limit, body_read, too_large,
                    "POST /api/digitize takes multipart/form-data (an image in the field \"file\") "
                    "or application/json (lettering: {\"text\": ...})");
                if (!j.contains("text") || !j["text"].is_string())
                    throw ApiError(400, "the JSON request needs \"text\" (a string; images go as multipart/form-data)");
                RequestOptions options;
                for (const auto& [key, value] : j.items())
                    if (key != "text") set_option(options, key, value, true);
                result = digitize_text(j["text"].get<std::string>(), std::move(options), limits_, start);
            }
            answer_result(res, std::move(result), start);
        });
        if (!body_read) res.set_header("Connection", "close");
    });

    http.Post(R"(/api/designs/([0-9a-f]{32})/sew)", [this, max_body, too_large](const Request& req, Response& res,
                                                                               const httplib::ContentReader& reader) {
        const auto start = Clock::now();
        BodyLimit limit{max_body};
        bool body_read = false;
        guarded(res, options_.log, [&] {
            if (req.is_multipart_form_data()) throw ApiError(415, "POST /api/designs/<id>/sew takes application/json");
            const nlohmann::json j = read_json_body(req, res, reader, limit, body_read, too_large,
                                                    "POST /api/designs/<id>/sew takes application/json");
            const auto design = kept(req.matches[1].str());
            answer_result(res, resew(*design, j, limits_, start), start);
        });
        if (!body_read) res.set_header("Connection", "close");
    });

    // httplib's own refusals (413 for a declared length over the limit, 400
    // for a request it cannot parse, 414, ...) get a JSON body too.
    http.set_error_handler(httplib::Server::HandlerWithResponse([too_large](const Request&, Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        answer_error(res, res.status, res.status == 413 ? too_large : default_message(res.status));
        return httplib::Server::HandlerResponse::Handled;
    }));
    http.set_exception_handler([this](const Request&, Response& res, std::exception_ptr ep) {
        try {
            if (ep) std::rethrow_exception(ep);
        } catch (const std::exception& e) {
            if (options_.log) std::fprintf(stderr, "satinflow: internal error: %s\n", one_line(e.what()).c_str());
        } catch (...) {
        }
        answer_error(res, 500, "internal error");
    });
    // A declared body over the limit is refused before it is sent.
    http.set_expect_100_continue_handler([max_body](const Request& req, Response& res) {
        const std::string length = req.get_header_value("Content-Length");
        uint64_t n = 0;
        const auto ec = std::from_chars(length.data(), length.data() + length.size(), n).ec;
        if (ec == std::errc() ? n > max_body : ec == std::errc::result_out_of_range) {
            res.status = 413;
            res.set_header("Connection", "close");
            return 413;
        }
        return 100;
    });
    if (options_.log) {
        http.set_logger([](const Request& req, const Response& res) {
            std::string path;
            for (char c : req.path.substr(0, 200)) path += (c > 0x20 && c < 0x7f) ? c : '?';
            std::fprintf(stderr, "%s %s %d\n", req.method.c_str(), path.c_str(), res.status);
        });
    }
}

}  // namespace satinflow::server
