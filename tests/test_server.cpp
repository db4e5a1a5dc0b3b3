// `satinflow serve` in this process, on an ephemeral port, through an HTTP
// client: an upload and every file it makes, lettering, JSON errors with
// their statuses (bad input, too large, nothing to sew, unknown paths and
// designs, wrong methods), no file outside the embedded assets, concurrent
// uploads, a clean stop; and the route table, the header sniffing, the
// options and the design store on their own.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <httplib.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/socket.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "design_store.hpp"
#include "listen_backlog.hpp"
#include "satinflow/geometry.hpp"
#include "api_error.hpp"
#include "raster/image_size.hpp"
#include "request_options.hpp"
#include "routes.hpp"
#include "server.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace satinflow::server;
using satinflow::test::read_text;

namespace {

std::string sample_png() { return read_text(fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png"); }

// A small binary PGM of a disk: a quick upload.
std::string disk_pgm(int size = 64) {
    std::string p = "P5 " + std::to_string(size) + " " + std::to_string(size) + " 255\n";
    const double c = (size - 1) / 2.0, r = size * 0.4;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) p += char((x - c) * (x - c) + (y - c) * (y - c) <= r * r ? 255 : 0);
    return p;
}

std::unique_ptr<httplib::Client> client(int port) {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port);
    c->set_connection_timeout(60);
    c->set_read_timeout(300);
    c->set_write_timeout(300);
    c->set_url_encode(false);  // paths go out exactly as written
    return c;
}

httplib::Result upload(httplib::Client& c, const std::string& bytes, const std::string& filename,
                       const std::vector<std::pair<std::string, std::string>>& fields = {}) {
    httplib::MultipartFormDataItems items{{"file", bytes, filename, "application/octet-stream"}};
    for (const auto& [k, v] : fields) items.push_back({k, v, "", ""});
    return c.Post("/api/digitize", items);
}

// The answer is a JSON error with this status and a one-line message.
void expect_error(const httplib::Result& r, int status) {
    ASSERT_TRUE(r) << "no answer: " << httplib::to_string(r.error());
    EXPECT_EQ(r->status, status) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/json; charset=utf-8");
    ASSERT_FALSE(r->body.empty());
    EXPECT_EQ(r->body.find('\n'), r->body.size() - 1) << r->body;
    const json j = json::parse(r->body, nullptr, false);
    ASSERT_TRUE(j.is_object()) << r->body;
    ASSERT_TRUE(j.contains("error") && j["error"].is_string()) << r->body;
    EXPECT_FALSE(j["error"].get<std::string>().empty());
    EXPECT_EQ(j.size(), 1u);
}

// One server for the tests that need no special limits.
class ServerTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        ServerOptions o;
        o.port = 0;
        o.workers = 4;
        server_ = new Server(o);
        server_->start();
    }
    static void TearDownTestSuite() {
        delete server_;
        server_ = nullptr;
    }
    static int port() { return server_->port(); }
    static Server* server_;
};

Server* ServerTest::server_ = nullptr;

TEST_F(ServerTest, UploadGivesDesignQualityAndEveryFile) {
    auto c = client(port());
    const auto r = upload(*c, sample_png(), "B.png", {{"width_mm", "50"}, {"underlay", "edge"}});
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/json; charset=utf-8");
    const json j = json::parse(r->body);
    const std::string id = j.at("id");
    EXPECT_EQ(id.size(), design_id_length);
    EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_EQ(j.at("design").at("shapes").size(), 1u);
    EXPECT_EQ(j.at("design").at("source"), "B.png");
    EXPECT_GT(j.at("design").at("px_per_mm").get<double>(), 0);
    const json& q = j.at("quality");
    for (const char* key : {"error3_crossings", "error4_regions_without_lines", "regions", "category", "coverage",
                            "spill_mm", "stitches", "thread_mm"})
        EXPECT_TRUE(q.contains(key)) << key;
    EXPECT_GT(q.at("stitches").get<int>(), 100);
    EXPECT_TRUE(j.at("ms").is_number());
    EXPECT_TRUE(j.at("warnings").is_array());

    const json& files = j.at("files");
    for (const char* key : {"dst", "pes", "jef", "exp", "csv", "inkstitch_svg", "design_json", "design_svg", "preview_png"})
        ASSERT_TRUE(files.contains(key)) << key;
    EXPECT_EQ(files.size(), design_file_kinds.size());
    for (const auto& [key, url] : files.items()) {
        const auto f = c->Get(url.get<std::string>());
        ASSERT_TRUE(f) << key;
        ASSERT_EQ(f->status, 200) << key << ": " << f->body;
        EXPECT_FALSE(f->body.empty()) << key;
        EXPECT_NE(f->get_header_value("Content-Disposition").find("filename=\"B."), std::string::npos) << key;
    }
    const auto dst = c->Get(files["dst"].get<std::string>());
    EXPECT_EQ(dst->body.substr(0, 3), "LA:");
    EXPECT_EQ(dst->body.size() % 3, 512 % 3);
    EXPECT_EQ(dst->get_header_value("Content-Type"), "application/octet-stream");
    EXPECT_EQ(c->Get(files["pes"].get<std::string>())->body.substr(0, 4), "#PES");
    const auto png = c->Get(files["preview_png"].get<std::string>());
    EXPECT_EQ(png->body.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
    const auto design = c->Get(files["design_json"].get<std::string>());
    EXPECT_EQ(design->get_header_value("Content-Type"), "application/json; charset=utf-8");
    EXPECT_EQ(json::parse(design->body), j.at("design"));
    const auto csv = c->Get(files["csv"].get<std::string>());
    EXPECT_EQ(csv->body.rfind("index,command,role,x_mm,y_mm\n", 0), 0u);
    const auto svg = c->Get(files["inkstitch_svg"].get<std::string>());
    EXPECT_NE(svg->body.find("<svg"), std::string::npos);
    EXPECT_EQ(svg->get_header_value("Content-Type"), "image/svg+xml; charset=utf-8");
}

TEST_F(ServerTest, SameUploadGivesSameFiles) {
    auto c = client(port());
    std::string dst[2];
    for (auto& d : dst) {
        const auto r = upload(*c, disk_pgm(), "disk.pgm");
        ASSERT_TRUE(r);
        ASSERT_EQ(r->status, 200) << r->body;
        d = c->Get(json::parse(r->body)["files"]["dst"].get<std::string>())->body;
    }
    EXPECT_EQ(dst[0], dst[1]);
    EXPECT_EQ(dst[0].substr(0, 7), "LA:disk");
}

TEST_F(ServerTest, LetteringFromJson) {
    auto c = client(port());
    const auto r = c->Post("/api/digitize", R"({"text": "Ab", "font": "Liberation Serif", "height_mm": 12, "zigzag_spacing": 0.45})",
                           "application/json");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    const json j = json::parse(r->body);
    EXPECT_EQ(j.at("quality").at("category"), "lettering");
    EXPECT_EQ(j.at("design").at("source").get<std::string>().rfind("text in ", 0), 0u);
    EXPECT_GE(j.at("design").at("shapes").size(), 2u);
    const auto dst = c->Get(j["files"]["dst"].get<std::string>());
    ASSERT_TRUE(dst);
    EXPECT_EQ(dst->body.substr(0, 7), "LA:text");
}

// The files of `satinflow digitize` / `satinflow text` and the server's,
// for the same input and options, byte for byte (for an image, the files
// that name its source, the design file and the Ink/Stitch SVG, name the
// path given on the command line and the upload's name in the server).
void expect_files_as_cli(httplib::Client& c, const json& answer, const fs::path& out, const std::string& stem,
                         bool with_source) {
    std::vector<std::pair<std::string, std::string>> files{{"dst", ".dst"}, {"pes", ".pes"}, {"jef", ".jef"},
                                                           {"exp", ".exp"}, {"csv", ".csv"}, {"preview_png", ".preview.png"}};
    if (with_source) {
        files.push_back({"inkstitch_svg", ".inkstitch.svg"});
        files.push_back({"design_json", ".design.json"});
        files.push_back({"design_svg", ".design.svg"});
    }
    for (const auto& [key, suffix] : files) {
        const auto f = c.Get(answer["files"][key].get<std::string>());
        ASSERT_TRUE(f) << key;
        const std::string cli = read_text(out / (stem + suffix));
        ASSERT_FALSE(cli.empty()) << stem + suffix;
        EXPECT_TRUE(f->body == cli) << key << " differs from " << stem + suffix;
    }
}

TEST_F(ServerTest, FilesAreTheCommandLines) {
    const fs::path dir = satinflow::test::fresh_temp_dir("server-as-cli");
    const fs::path sample = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
    auto run = satinflow::test::run_cli("digitize '" + sample.string() + "' -o '" + (dir / "image").string() +
                                            "' --width-mm 50 --underlay edge --zigzag-spacing 0.5",
                                        dir);
    ASSERT_EQ(run.code, 0) << run.err;
    auto c = client(port());
    auto r = upload(*c, sample_png(), "B.png", {{"width_mm", "50"}, {"underlay", "edge"}, {"zigzag_spacing", "0.5"}});
    ASSERT_EQ(r->status, 200) << r->body;
    expect_files_as_cli(*c, json::parse(r->body), dir / "image", "B", false);

    run = satinflow::test::run_cli("text 'Ab' --height-mm 12 -o '" + (dir / "text").string() + "'", dir);
    ASSERT_EQ(run.code, 0) << run.err;
    r = c->Post("/api/digitize", R"({"text": "Ab", "height_mm": 12})", "application/json");
    ASSERT_EQ(r->status, 200) << r->body;
    expect_files_as_cli(*c, json::parse(r->body), dir / "text", "text", true);
    fs::remove_all(dir);
}

TEST_F(ServerTest, NotAnImageIs400) {
    auto c = client(port());
    const auto r = upload(*c, "hello, this is no image\n", "notes.txt");
    expect_error(r, 400);
    EXPECT_NE(r->body.find("not a PNG or PNM image"), std::string::npos) << r->body;
    const std::string png = sample_png();
    expect_error(upload(*c, png.substr(0, png.size() / 2), "half.png"), 400);
    expect_error(upload(*c, "", "empty.png"), 400);
}

TEST_F(ServerTest, BadRequestsAre400) {
    auto c = client(port());
    // Missing field, unknown option, option out of range or of the wrong type.
    expect_error(c->Post("/api/digitize", httplib::MultipartFormDataItems{{"width_mm", "40", "", ""}}), 400);
    expect_error(upload(*c, disk_pgm(), "d.pgm", {{"bogus", "1"}}), 400);
    expect_error(upload(*c, disk_pgm(), "d.pgm", {{"T", "5000"}}), 400);
    expect_error(upload(*c, disk_pgm(), "d.pgm", {{"T", "abc"}}), 400);
    expect_error(upload(*c, disk_pgm(), "d.pgm", {{"underlay", "sideways"}}), 400);
    expect_error(upload(*c, disk_pgm(), "d.pgm", {{"font", "Liberation Serif"}}), 400);
    // Lettering: malformed JSON, no text, bad values, fonts that are no family.
    expect_error(c->Post("/api/digitize", "{\"text\": ", "application/json"), 400);
    expect_error(c->Post("/api/digitize", "[1, 2]", "application/json"), 400);
    // A number beyond a double (nlohmann's out_of_range; found by fuzz_server).
    expect_error(c->Post("/api/digitize", R"({"text": "a", "height_mm": 1e400})", "application/json"), 400);
    expect_error(c->Post("/api/digitize", R"({"height_mm": 10})", "application/json"), 400);
    expect_error(c->Post("/api/digitize", R"({"text": "A", "height_mm": "tall"})", "application/json"), 400);
    expect_error(c->Post("/api/digitize", R"({"text": "A", "height_mm": [10]})", "application/json"), 400);
    expect_error(c->Post("/api/digitize", R"({"text": "   "})", "application/json"), 400);
    expect_error(c->Post("/api/digitize", R"({"text": "A", "font": "/etc/passwd"})", "application/json"), 400);
    expect_error(c->Post("/api/digitize", R"({"text": "A", "font": "No Such Family Here"})", "application/json"), 400);
    expect_error(c->Post("/api/digitize", "{\"text\": \"\xff\xfe\"}", "application/json"), 400);
    // Neither multipart nor JSON.
    expect_error(c->Post("/api/digitize", "x", "text/plain"), 415);
}

TEST_F(ServerTest, NothingToSewIs422) {
    auto c = client(port());
    std::string blank = "P5 20 20 255\n" + std::string(400, '\0');
    expect_error(upload(*c, blank, "blank.pgm"), 422);
    std::string speck = blank;
    speck[13 + 210] = char(255);
    expect_error(upload(*c, speck, "speck.pgm"), 422);
}

TEST_F(ServerTest, OverTheDesignSizeIs413) {
    auto c = client(port());
    expect_error(upload(*c, disk_pgm(), "d.pgm", {{"width_mm", "5000"}}), 413);
    expect_error(upload(*c, disk_pgm(), "d.pgm", {{"scale", "64"}}), 413);
}

// Everything outside the server a page or script names: http(s) addresses
// other than the SVG namespace (a name, never fetched).
size_t external_references(std::string text) {
    const std::string svg_ns = "http://www.w3.org/2000/svg";
    for (size_t p; (p = text.find(svg_ns)) != std::string::npos;) text.erase(p, svg_ns.size());
    return satinflow::test::count_of(text, "http://") + satinflow::test::count_of(text, "https://");
}

// The names after `prefix` up to the next quote: "/assets/x.js" in the
// page, "./x.js" in an import.
std::vector<std::string> referenced(const std::string& text, const std::string& prefix) {
    std::vector<std::string> out;
    for (size_t p = text.find(prefix); p != std::string::npos; p = text.find(prefix, p + 1)) {
        const size_t from = p + prefix.size(), end = text.find_first_of("\"'", from);
        if (end != std::string::npos) out.push_back(text.substr(from, end - from));
    }
    return out;
}

TEST_F(ServerTest, PageAndAssetsAreEmbedded) {
    auto c = client(port());
    std::string page;
    for (const char* path : {"/", "/assets/index.html"}) {
        const auto r = c->Get(path);
        ASSERT_TRUE(r) << path;
        EXPECT_EQ(r->status, 200) << path;
        EXPECT_EQ(r->get_header_value("Content-Type"), "text/html; charset=utf-8");
        EXPECT_NE(r->body.find("<title>satinflow"), std::string::npos);
        EXPECT_EQ(external_references(r->body), 0u) << path;
        page = r->body;
    }
    // Every stylesheet and script the page names, and every module those
    // scripts import, is served; none reaches outside the server.
    std::vector<std::string> names = referenced(page, "/assets/");
    ASSERT_FALSE(names.empty());
    std::vector<std::string> seen;
    bool api = false;
    while (!names.empty()) {
        const std::string name = names.back();
        names.pop_back();
        if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
        seen.push_back(name);
        const auto r = c->Get("/assets/" + name);
        ASSERT_TRUE(r) << name;
        ASSERT_EQ(r->status, 200) << name;
        EXPECT_EQ(external_references(r->body), 0u) << name;
        if (name.ends_with(".js")) {
            EXPECT_EQ(r->get_header_value("Content-Type").rfind("text/javascript", 0), 0u) << name;
            for (const std::string& m : referenced(r->body, "from \"./")) names.push_back(m);
        }
        api = api || r->body.find("/api/digitize") != std::string::npos;
    }
    EXPECT_GE(seen.size(), 3u);
    EXPECT_TRUE(api) << "no script posts to /api/digitize";
    const auto head = c->Head("/");
    ASSERT_TRUE(head);
    EXPECT_EQ(head->status, 200);
    EXPECT_TRUE(head->body.empty());
}

TEST_F(ServerTest, NoFileOutsideTheAssets) {
    auto c = client(port());
    for (const char* path :
         {"/assets/../CMakeLists.txt", "/%2e%2e/%2e%2e/etc/passwd", "/assets/%2e%2e%2fREADME.md", "/assets//etc/passwd",
          "/assets/..%5cREADME.md", "/assets/..\\README.md", "/assets/index.html%00", "/assets/index.html%00.png",
          "/assets/%2fetc%2fpasswd", "/assets/", "/assets", "/assets/.", "/assets/..", "/..", "/../CMakeLists.txt",
          "//etc/passwd", "/etc/passwd", "/README.md", "/CMakeLists.txt", "/index.html/../CMakeLists.txt",
          "/assets/./index.html", "/assets/INDEX.HTML", "/server/assets/index.html", "/assets/C:%5cWindows%5cwin.ini",
          "/api/designs/../../CMakeLists.txt", "/api/designs/%2e%2e/%2e%2e/etc/passwd", "/api/health/", "/%00"}) {
        const auto r = c->Get(path);
        expect_error(r, 404);
        EXPECT_EQ(r->body.find("cmake_minimum_required"), std::string::npos) << path;
        EXPECT_EQ(r->body.find("root:"), std::string::npos) << path;
        EXPECT_EQ(r->body.find("satinflow is an automatic"), std::string::npos) << path;
    }
}

TEST_F(ServerTest, UnknownDesignIs404) {
    auto c = client(port());
    expect_error(c->Get("/api/designs/0123456789abcdef0123456789abcdef/design.dst"), 404);
    expect_error(c->Get("/api/designs/not-an-id/design.dst"), 404);
    const auto r = upload(*c, disk_pgm(), "d.pgm");
    ASSERT_EQ(r->status, 200);
    const std::string id = json::parse(r->body)["id"];
    expect_error(c->Get("/api/designs/" + id + "/secret.txt"), 404);
    expect_error(c->Get("/api/designs/" + id + "/../design.dst"), 404);
    expect_error(c->Get("/api/designs/" + id), 404);
    EXPECT_EQ(c->Get("/api/designs/" + id + "/design.exp")->status, 200);
}

TEST_F(ServerTest, WrongMethodIs405) {
    auto c = client(port());
    auto r = c->Get("/api/digitize");
    expect_error(r, 405);
    EXPECT_EQ(r->get_header_value("Allow"), "POST");
    r = c->Post("/api/health", "{}", "application/json");
    expect_error(r, 405);
    EXPECT_EQ(r->get_header_value("Allow"), "GET, HEAD");
    expect_error(c->Put("/", "x", "text/plain"), 405);
    expect_error(c->Delete("/api/designs/0123456789abcdef0123456789abcdef/design.dst"), 405);
    expect_error(c->Options("/api/digitize"), 405);
    // No route at all stays 404 whatever the method.
    expect_error(c->Post("/nowhere", "x", "text/plain"), 404);
}

TEST_F(ServerTest, HealthAnswers) {
    auto c = client(port());
    const auto r = c->Get("/api/health");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200);
    const json j = json::parse(r->body);
    EXPECT_EQ(j.at("ok"), true);
    EXPECT_EQ(j.at("version"), SATINFLOW_VERSION);
    EXPECT_EQ(j.at("workers"), 4);
}

TEST_F(ServerTest, SixteenConcurrentUploadsAreAllAnswered) {
    const std::string png = sample_png();
    std::vector<int> status(16, -1);
    std::vector<std::string> ids(16), errors(16);
    std::vector<std::thread> threads;
    for (int i = 0; i < 16; ++i)
        threads.emplace_back([&, i] {
            auto c = client(port());
            const auto r = upload(*c, png, "B.png");
            if (!r) {
                errors[i] = httplib::to_string(r.error());
                return;
            }
            status[i] = r->status;
            if (r->status == 200) ids[i] = json::parse(r->body).value("id", "");
        });
    for (auto& t : threads) t.join();
    for (int i = 0; i < 16; ++i) EXPECT_EQ(status[i], 200) << "upload " << i << ": " << errors[i];
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(std::unique(ids.begin(), ids.end()), ids.end());
    auto c = client(port());
    for (const auto& id : ids) EXPECT_EQ(c->Get("/api/designs/" + id + "/design.dst")->status, 200);
}

// How many of n connections to a socket that listens on the loopback at
// `address` (and never accepts) get through their handshake: a connection
// the kernel has no room for in the socket's queue has its SYN dropped and
// waits for the retry a second later, and the wait here is half of that.
// The connections the listener holds are taken and closed after.
int connections_through(int listener, const sockaddr_in& address, int n) {
    std::vector<pollfd> fds;
    for (int k = 0; k < n; ++k) {
        const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
        ::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address);
        fds.push_back({fd, POLLOUT, 0});
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    int through = 0;
    for (auto& p : fds) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
        pollfd one = p;
        int error = 1;
        socklen_t length = sizeof error;
        if (::poll(&one, 1, int(std::max<int64_t>(0, left.count()))) == 1 &&
            ::getsockopt(p.fd, SOL_SOCKET, SO_ERROR, &error, &length) == 0 && error == 0)
            ++through;
    }
    for (auto& p : fds) ::close(p.fd);
    const int flags = ::fcntl(listener, F_GETFL);
    ::fcntl(listener, F_SETFL, flags | O_NONBLOCK);
    for (int fd; (fd = ::accept(listener, nullptr, nullptr)) >= 0;) ::close(fd);
    ::fcntl(listener, F_SETFL, flags);
    return through;
}

// A burst of connections is not left to the clients' SYN retries: a socket
// listening with a backlog of 1 lets only a few of sixteen through at once,
// and all of them once its backlog is widened.
TEST(ServerLimits, WidenedBacklogTakesABurstOfConnections) {
    const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(listener, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    ASSERT_EQ(::listen(listener, 1), 0);
    socklen_t length = sizeof address;
    ASSERT_EQ(::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length), 0);
    EXPECT_LT(connections_through(listener, address, 16), 16);  // (the premise)
    EXPECT_EQ(widen_listen_backlog(ntohs(address.sin_port)), 1);
    EXPECT_EQ(connections_through(listener, address, 16), 16);
    ::close(listener);
}

TEST(ServerLimits, OversizedBodyIs413) {
    ServerOptions o;
    o.port = 0;
    o.workers = 2;
    o.max_upload_mb = 1;
    Server s(o);
    s.start();
    auto c = client(s.port());
    const std::string big(2 << 20, 'x');
    const auto r = upload(*c, big, "big.png");
    expect_error(r, 413);
    EXPECT_NE(r->body.find("1 MiB"), std::string::npos) << r->body;
    expect_error(c->Post("/api/digitize", "{\"text\": \"" + big + "\"}", "application/json"), 413);
    // A body without a declared length is counted as it comes.
    size_t sent = 0;
    const auto chunked = c->Post(
        "/api/digitize",
        [&](size_t, httplib::DataSink& sink) {
            if (sent >= (3u << 20)) {
                sink.done();
                return true;
            }
            const std::string block(64 << 10, 'y');
            sent += block.size();
            return sink.write(block.data(), block.size());
        },
        "application/json");
    if (chunked) expect_error(chunked, 413);  // the server may close before the client reads
    // Under the limit still works.
    EXPECT_EQ(upload(*c, disk_pgm(), "d.pgm")->status, 200);
}

TEST(ServerLimits, PixelLimitIs413) {
    ServerOptions o;
    o.port = 0;
    o.workers = 1;
    o.max_pixels = 10000;
    Server s(o);
    s.start();
    auto c = client(s.port());
    const auto r = upload(*c, sample_png(), "B.png");  // 500 x 500
    expect_error(r, 413);
    EXPECT_NE(r->body.find("250000 pixels"), std::string::npos) << r->body;
    // A PNG header that declares a huge image is refused before decoding.
    std::string huge = sample_png();
    const unsigned char side[8] = {0, 0, 0xC3, 0x50, 0, 0, 0xC3, 0x50};  // 50000 x 50000
    huge.replace(16, 8, reinterpret_cast<const char*>(side), 8);
    expect_error(upload(*c, huge, "huge.png"), 413);
    expect_error(upload(*c, "P5 100000 100000 255\n", "huge.pgm"), 413);
    EXPECT_EQ(upload(*c, disk_pgm(64), "d.pgm")->status, 200);  // 4096 pixels
}

TEST(ServerLimits, OverTheTimeIs503AndTheServerGoesOn) {
    ServerOptions o;
    o.port = 0;
    o.workers = 1;
    o.timeout_s = 1;
    Server s(o);
    s.start();
    auto c = client(s.port());
    // Noise of 1500 x 1500 pixels: tens of thousands of shapes, far more
    // than a second's work; the pipeline stops before the next shape once
    // the second is out.
    std::string noise = "P5 1500 1500 255\n";
    uint32_t v = 12345;
    for (int i = 0; i < 1500 * 1500; ++i) {
        v = v * 1664525u + 1013904223u;
        noise += char((v >> 24) & 1 ? 255 : 0);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = upload(*c, noise, "noise.pgm", {{"min_area", "0"}});
    expect_error(r, 503);
    EXPECT_NE(r->body.find("--timeout-s"), std::string::npos) << r->body;
    const double s_taken = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ 503 after %.2f s ]\n", s_taken);
    // The worker is free again: a small upload is answered.
    EXPECT_EQ(upload(*c, disk_pgm(64), "d.pgm")->status, 200);
}

TEST(ServerLimits, StoreKeepsTheLatest) {
    ServerOptions o;
    o.port = 0;
    o.workers = 1;
    o.store_designs = 2;
    Server s(o);
    s.start();
    auto c = client(s.port());
    std::vector<std::string> ids;
    for (int i = 0; i < 3; ++i) {
        const auto r = upload(*c, disk_pgm(48 + 8 * i), "d.pgm");
        ASSERT_EQ(r->status, 200);
        ids.push_back(json::parse(r->body)["id"]);
    }
    expect_error(c->Get("/api/designs/" + ids[0] + "/design.dst"), 404);
    EXPECT_EQ(c->Get("/api/designs/" + ids[1] + "/design.dst")->status, 200);
    EXPECT_EQ(c->Get("/api/designs/" + ids[2] + "/design.dst")->status, 200);
}

TEST(ServerLife, StopsCleanly) {
    ServerOptions o;
    o.port = 0;
    o.workers = 2;
    Server s(o);
    s.start();
    const int port = s.port();
    EXPECT_GT(port, 0);
    {
        auto c = client(port);
        EXPECT_EQ(c->Get("/api/health")->status, 200);
    }
    s.stop();
    s.stop();  // twice is fine
    auto c = client(port);
    c->set_connection_timeout(2);
    EXPECT_FALSE(c->Get("/api/health"));
    EXPECT_THROW(s.start(), std::runtime_error);  // a server runs once
}

TEST(ServerLife, StartsAndStopsWithoutRequests) {
    for (int i = 0; i < 3; ++i) {
        ServerOptions o;
        o.port = 0;
        o.workers = 1;
        Server s(o);
        s.start();
    }
    ServerOptions never;
    Server unused(never);  // never started: nothing to stop
}

TEST(ServerLife, BusyPortIsAnError) {
    ServerOptions o;
    o.port = 0;
    Server a(o);
    a.start();
    o.port = a.port();
    Server b(o);
    EXPECT_THROW(b.start(), std::runtime_error);
    ServerOptions bad;
    bad.port = 0;
    bad.timeout_s = 0;
    Server c(bad);
    EXPECT_THROW(c.start(), std::runtime_error);
}

TEST(ServerRoutes, OnlyExactNames) {
    EXPECT_EQ(route_for("/").kind, RouteKind::page);
    EXPECT_EQ(route_for("/").asset, "index.html");
    EXPECT_EQ(route_for("/assets/index.html").kind, RouteKind::asset);
    EXPECT_EQ(route_for("/api/health").kind, RouteKind::health);
    EXPECT_EQ(route_for("/api/digitize").kind, RouteKind::digitize);
    const Route d = route_for("/api/designs/0123456789abcdef0123456789abcdef/preview.png");
    EXPECT_EQ(d.kind, RouteKind::design_file);
    EXPECT_EQ(d.id, "0123456789abcdef0123456789abcdef");
    EXPECT_EQ(d.file, "preview.png");
    using namespace std::string_view_literals;
    for (std::string_view p : std::initializer_list<std::string_view>{"", "//", "/index.html", "/assets/../index.html", "/assets/./index.html",
                               "/assets/index.html/", "/assets/index.html\0"sv, "/assets/\\index.html",
                               "/api/digitize/", "/api/designs/0123456789ABCDEF0123456789ABCDEF/design.dst",
                               "/api/designs/0123456789abcdef0123456789abcdef/design.dst/",
                               "/api/designs/0123456789abcdef0123456789abcdef//design.dst",
                               "/api/designs/0123456789abcdef0123456789abcde/design.dst"})
        EXPECT_EQ(route_for(p).kind, RouteKind::none) << p;
    EXPECT_TRUE(route_for("/api/digitize").allows("POST"));
    EXPECT_FALSE(route_for("/api/digitize").allows("GET"));
    EXPECT_TRUE(route_for("/").allows("HEAD"));
    EXPECT_FALSE(route_for("/").allows("POST"));
}

TEST(ServerImageSize, FromTheHeader) {
    using satinflow::declared_image_size;
    const auto png = declared_image_size(sample_png());
    ASSERT_TRUE(png);
    EXPECT_EQ(png->width, 500u);
    EXPECT_EQ(png->height, 500u);
    const auto pnm = declared_image_size("P2\n# a comment\n 640 # more\n480\n255\n");
    ASSERT_TRUE(pnm);
    EXPECT_EQ(pnm->width, 640u);
    EXPECT_EQ(pnm->height, 480u);
    EXPECT_FALSE(declared_image_size("P5 12"));
    EXPECT_FALSE(declared_image_size("P5 99999999999999999 1 255\n"));
    EXPECT_FALSE(declared_image_size("GIF89a"));
    EXPECT_FALSE(declared_image_size(std::string("\x89PNG\r\n\x1a\n", 8)));
}

// The command-line tool's look at an input before it decides on huge pages:
// the header's size for a PNG or PNM file, nothing for anything else (and a
// pipe is not read from, which would take its bytes from the decoder).
TEST(ImageSize, OfAFile) {
    using satinflow::declared_image_size_of_file;
    const fs::path dir = satinflow::test::fresh_temp_dir("image_size_of_file");
    const fs::path b = fs::path(SATINFLOW_SOURCE_DIR) / "samples" / "B.png";
    const auto png = declared_image_size_of_file(b.string());
    ASSERT_TRUE(png);
    EXPECT_EQ(png->width, 500u);
    EXPECT_EQ(png->height, 500u);
    {
        std::ofstream(dir / "big.pgm") << "P5\n# " << std::string(40000, 'x') << "\n4100 3000\n255\n";
        std::ofstream(dir / "text.txt") << "not an image";
    }
    const auto pgm = declared_image_size_of_file((dir / "big.pgm").string());
    ASSERT_TRUE(pgm);
    EXPECT_EQ(pgm->width, 4100u);
    EXPECT_EQ(pgm->height, 3000u);
    EXPECT_FALSE(declared_image_size_of_file((dir / "text.txt").string()));
    EXPECT_FALSE(declared_image_size_of_file((dir / "missing.png").string()));
    EXPECT_FALSE(declared_image_size_of_file(dir.string()));
    ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
    EXPECT_FALSE(declared_image_size_of_file((dir / "pipe").string()));  // returns at once, unopened
    fs::remove_all(dir);
}

TEST(ServerOptionsParsing, NamesRangesAndTypes) {
    RequestOptions o;
    set_option(o, "width_mm", std::string_view("42.5"), false);
    EXPECT_EQ(o.digitize.width_mm, 42.5);
    set_option(o, "pull-compensation", json(0.3), false);
    EXPECT_EQ(o.stitch.pull_compensation_mm, 0.3);
    set_option(o, "underlay", std::string_view("edge-zigzag"), false);
    EXPECT_EQ(o.stitch.underlay, satinflow::UnderlayChoice::edge_zigzag);
    set_option(o, "linear", json(true), false);
    EXPECT_TRUE(o.digitize.pipeline.skeleton.linear);
    set_option(o, "invert", std::string_view("on"), false);
    EXPECT_TRUE(o.digitize.pipeline.foreground.invert);
    set_option(o, "font", json("DejaVu Sans"), true);
    EXPECT_EQ(o.font, "DejaVu Sans");
    auto status_of = [&](auto&& f) {
        try {
            f();
        } catch (const ApiError& e) {
            return e.status();
        }
        return 0;
    };
    EXPECT_EQ(status_of([&] { set_option(o, "T", std::string_view("1e9"), false); }), 400);
    EXPECT_EQ(status_of([&] { set_option(o, "T", std::string_view("nan"), false); }), 400);
    EXPECT_EQ(status_of([&] { set_option(o, "T", std::string_view("2px"), false); }), 400);
    EXPECT_EQ(status_of([&] { set_option(o, "T", json::array(), false); }), 400);
    EXPECT_EQ(status_of([&] { set_option(o, "threads", json(4), false); }), 400);
    EXPECT_EQ(status_of([&] { set_option(o, "max_pixels", json(4), false); }), 400);
    EXPECT_EQ(status_of([&] { set_option(o, "name", json("../x"), false); }), 400);
    EXPECT_EQ(status_of([&] { set_option(o, "font", json("A"), false); }), 400);
    EXPECT_FALSE(option_names().empty());
}

// Uploads B and returns the answer's JSON.
json upload_b(httplib::Client& c) {
    const auto r = upload(c, sample_png(), "B.png", {{"width_mm", "50"}});
    EXPECT_TRUE(r && r->status == 200) << (r ? r->body : httplib::to_string(r.error()));
    return r && r->status == 200 ? json::parse(r->body) : json::object();
}

httplib::Result post_json(httplib::Client& c, const std::string& path, const json& body) {
    return c.Post(path, body.dump(), "application/json");
}

// A point of a cubic Bezier given as the design file writes it.
satinflow::Vec2 bezier_at(const json& control_points, double t) {
    satinflow::Bezier b;
    for (int i = 0; i < 4; ++i) b.p[size_t(i)] = {control_points[i][0].get<double>(), control_points[i][1].get<double>()};
    return b.eval(t);
}

TEST_F(ServerTest, PointQueryGivesTheMouseToolsPoints) {
    auto c = client(port());
    const json a = upload_b(*c);
    ASSERT_TRUE(a.contains("id"));
    const json& shape = a["design"]["shapes"][0];
    const std::string base = "/api/designs/" + a["id"].get<std::string>() + "/point";
    // Points inside and around the B.
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{{250, 250}, {150, 100}, {400, 300}, {10, 10}}) {
        SCOPED_TRACE(std::to_string(x) + ", " + std::to_string(y));
        const auto r = c->Get(base + "?x=" + std::to_string(x) + "&y=" + std::to_string(y));
        ASSERT_TRUE(r);
        ASSERT_EQ(r->status, 200) << r->body;
        const json q = json::parse(r->body);
        EXPECT_EQ(q["shape"], 0);
        // The boundary point is on the boundary curve it names, at q, and
        // `distance` is its distance from the query point.
        const json& b = q["boundary"];
        const satinflow::Vec2 on = bezier_at(shape["boundary_curves"][b["curve"].get<int>()]["control_points"],
                                             b["q"].get<double>());
        EXPECT_NEAR(on.x, b["point"][0].get<double>(), 1e-6);
        EXPECT_NEAR(on.y, b["point"][1].get<double>(), 1e-6);
        EXPECT_NEAR(std::hypot(on.x - x, on.y - y), b["distance"].get<double>(), 1e-6);
        const json& k = q["skeleton"];
        const satinflow::Vec2 sk = bezier_at(shape["skeleton_curves"][k["curve"].get<int>()]["control_points"],
                                             k["t"].get<double>());
        EXPECT_NEAR(std::hypot(sk.x - x, sk.y - y), k["distance"].get<double>(), 1e-6);
        EXPECT_TRUE(q["chain"].is_object());
        // At least one side maps to the boundary, on a curve of this shape.
        EXPECT_TRUE(q["left"].is_object() || q["right"].is_object());
        for (const char* side : {"left", "right"}) {
            if (!q[side].is_object()) continue;
            EXPECT_LT(q[side]["curve"].get<size_t>(), shape["boundary_curves"].size());
        }
    }
    expect_error(c->Get(base + "?x=1"), 400);
    expect_error(c->Get(base + "?x=nan&y=2"), 400);
    expect_error(c->Get(base + "?x=1e999&y=2"), 400);
    expect_error(c->Get("/api/designs/" + std::string(32, '0') + "/point?x=1&y=2"), 404);
    expect_error(c->Post(base, "{}", "application/json"), 405);
}

TEST_F(ServerTest, SewWithEditsGivesANewDesign) {
    auto c = client(port());
    const json a = upload_b(*c);
    ASSERT_TRUE(a.contains("id"));
    const std::string id = a["id"];
    const json& lines = a["design"]["shapes"][0]["direction_lines"];
    ASSERT_GE(lines.size(), 2u);
    const json& l0 = lines[0];
    const double cx = (l0["a"]["x"].get<double>() + l0["b"]["x"].get<double>()) / 2,
                 cy = (l0["a"]["y"].get<double>() + l0["b"]["y"].get<double>()) / 2;
    const json edits = json::array({{{"op", "set"}, {"shape", 0}, {"line", 0}, {"center", {cx, cy}}, {"angle_deg", 10}},
                                    {{"op", "delete"}, {"shape", 0}, {"line", 1}}});
    const auto r = post_json(*c, "/api/designs/" + id + "/sew", {{"edits", edits}, {"zigzag_spacing", 0.5}});
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    const json b = json::parse(r->body);
    EXPECT_NE(b["id"], id);
    const json& after = b["design"]["shapes"][0]["direction_lines"];
    EXPECT_EQ(after.size(), lines.size() - 1);
    EXPECT_EQ(after[0]["kind"], "manual");
    EXPECT_EQ(after[1]["a"], lines[2]["a"]);
    EXPECT_NE(b["quality"]["stitches"], a["quality"]["stitches"]);
    // The files are the edited design's; the first design is still there.
    const auto dst_a = c->Get(a["files"]["dst"].get<std::string>()), dst_b = c->Get(b["files"]["dst"].get<std::string>());
    ASSERT_TRUE(dst_a && dst_b);
    EXPECT_EQ(dst_a->status, 200);
    EXPECT_EQ(dst_b->status, 200);
    EXPECT_NE(dst_a->body, dst_b->body);
    const json file = json::parse(c->Get(b["files"]["design_json"].get<std::string>())->body);
    EXPECT_EQ(file["shapes"][0]["direction_lines"], after);
    // No edits and no options: the same stitches as the first answer.
    const auto same = post_json(*c, "/api/designs/" + id + "/sew", json::object());
    ASSERT_TRUE(same && same->status == 200);
    EXPECT_EQ(c->Get(json::parse(same->body)["files"]["dst"].get<std::string>())->body, dst_a->body);

    const std::string sew = "/api/designs/" + id + "/sew";
    expect_error(post_json(*c, sew, {{"T", 2}}), 400);  // changes the design
    expect_error(post_json(*c, sew, {{"edits", {{{"op", "turn"}, {"shape", 0}}}}}), 400);
    expect_error(post_json(*c, sew, {{"edits", {{{"op", "delete"}, {"shape", 0}, {"line", 999}}}}}), 400);
    expect_error(post_json(*c, sew, {{"edits", {{{"op", "add"}, {"shape", 0}, {"center", {1, 1}}, {"angle_deg", 0}}}}}),
                 400);  // outside the shape
    expect_error(post_json(*c, sew, {{"edits", {{{"op", "delete"}, {"shape", 0}, {"line", 0}, {"x", 1}}}}}), 400);
    expect_error(post_json(*c, sew, json::array()), 400);
    expect_error(c->Post(sew, "{", "application/json"), 400);
    expect_error(c->Post(sew, "{}", "text/plain"), 415);
    expect_error(post_json(*c, "/api/designs/" + std::string(32, 'a') + "/sew", json::object()), 404);
    expect_error(c->Get(sew), 405);
}

// A browser always asks for brotli; the answers come uncompressed (on
// loopback compressing costs more time than it saves), JSON and files alike.
TEST_F(ServerTest, AnswersAreNotCompressed) {
    auto c = client(port());
    c->set_default_headers({{"Accept-Encoding", "gzip, deflate, br"}});
    c->set_decompress(false);
    httplib::MultipartFormDataItems items{{"file", sample_png(), "B.png", "application/octet-stream"}};
    const auto r = c->Post("/api/digitize", items);
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body.substr(0, 200);
    EXPECT_FALSE(r->has_header("Content-Encoding")) << r->get_header_value("Content-Encoding");
    const json a = json::parse(r->body);
    for (const char* key : {"design_json", "skeleton_json", "design_svg", "inkstitch_svg"}) {
        const auto f = c->Get(a["files"][key].get<std::string>());
        ASSERT_TRUE(f && f->status == 200) << key;
        EXPECT_FALSE(f->has_header("Content-Encoding")) << key << ": " << f->get_header_value("Content-Encoding");
    }
    const auto e = c->Get("/api/designs/" + std::string(32, '0') + "/design.json");
    ASSERT_TRUE(e);
    EXPECT_FALSE(e->has_header("Content-Encoding"));
}

TEST_F(ServerTest, SkeletonFileAndFontsAndSvgUploads) {
    auto c = client(port());
    const json a = upload_b(*c);
    ASSERT_TRUE(a.contains("files"));
    const auto sk = c->Get(a["files"]["skeleton_json"].get<std::string>());
    ASSERT_TRUE(sk && sk->status == 200);
    const json skeleton = json::parse(sk->body);
    EXPECT_EQ(skeleton["format"], "satinflow-skeleton");
    ASSERT_EQ(skeleton["shapes"].size(), 1u);
    EXPECT_EQ(skeleton["shapes"][0]["cycles"], 2);
    EXPECT_EQ(skeleton["shapes"][0]["skeleton_curves"].size(), a["design"]["shapes"][0]["skeleton_curves"].size());

    const auto f = c->Get("/api/fonts");
    ASSERT_TRUE(f && f->status == 200);
    const json fonts = json::parse(f->body)["fonts"];
    EXPECT_NE(std::find(fonts.begin(), fonts.end(), "Liberation Sans"), fonts.end()) << fonts.dump();
    EXPECT_TRUE(std::is_sorted(fonts.begin(), fonts.end()));

    const std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg" width="40mm" height="20mm" viewBox="0 0 40 20">)"
                            R"(<rect x="2" y="2" width="36" height="6" fill="#d2232d"/>)"
                            R"(<circle cx="20" cy="14" r="5" fill="#1e3c96"/></svg>)";
    const auto r = upload(*c, svg, "logo.svg");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    const json d = json::parse(r->body)["design"];
    EXPECT_EQ(d["layers"].size(), 2u);
    EXPECT_NEAR(d["working"]["width"].get<double>() / d["px_per_mm"].get<double>(), 40, 4);
    expect_error(upload(*c, "<svg xmlns=\"http://www.w3.org/2000/svg\"", "broken.svg"), 400);
}

TEST(ServerDesignStore, LeastRecentlyUsedGoesFirst) {
    DesignStore store(2, 1 << 20);
    auto design = [](size_t bytes) {
        auto d = std::make_shared<StoredDesign>();
        d->machine_files[0] = std::string(bytes, 'x');
        return d;
    };
    const std::string a = store.put(design(10)), b = store.put(design(10));
    EXPECT_NE(a, b);
    EXPECT_TRUE(store.get(a));  // a is now the most recent
    const std::string c = store.put(design(10));
    EXPECT_TRUE(store.get(a));
    EXPECT_FALSE(store.get(b));
    EXPECT_TRUE(store.get(c));
    EXPECT_EQ(store.size(), 2u);
    // Over the byte limit only the newest stays.
    const std::string big = store.put(design(2 << 20));
    EXPECT_EQ(store.size(), 1u);
    EXPECT_TRUE(store.get(big));
}

}  // namespace

namespace {

TEST(ServerCli, OptionsOutOfRangeAreExit2) {
    const fs::path dir = satinflow::test::fresh_temp_dir("server-cli");
    for (const char* args : {"serve --port 70000", "serve --workers -1", "serve --max-upload-mb 0", "serve --timeout-s 0",
                             "serve --bogus"}) {
        const auto r = satinflow::test::run_cli(args, dir);
        EXPECT_EQ(r.code, 2) << args;
        EXPECT_EQ(r.err.rfind("satinflow: ", 0), 0u) << r.err;
    }
    const auto help = satinflow::test::run_cli("serve --help", dir);
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("--max-upload-mb"), std::string::npos);
    fs::remove_all(dir);
}

}  // namespace
