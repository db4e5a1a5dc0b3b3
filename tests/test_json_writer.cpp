// The streaming JSON writer against nlohmann::json's own dump: random
// documents written both ways must give the same bytes, and misuse (members
// out of name order, unbalanced nesting) must be refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "io/json_writer.hpp"

using nlohmann::json;
using satinflow::JsonWriter;

namespace {

// Doubles of every kind: integral, rounded to a few decimals, tiny, huge,
// subnormal, negative zero, and any bit pattern (NaN and infinities too,
// which dump() and the writer both write as null).
double random_double(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> kind(0, 7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    switch (kind(rng)) {
        case 0: return std::round(unit(rng) * 5000);
        case 1: return std::round(unit(rng) * 1e8) / 1e4;
        case 2: return unit(rng) * 1e-7;
        case 3: return unit(rng) * 1e300;
        case 4: return std::numeric_limits<double>::denorm_min() * double(rng() % 1000);
        case 5: return -0.0;
        case 6: {
            const uint64_t bits = rng();
            double d;
            std::memcpy(&d, &bits, sizeof d);
            return d;
        }
        default: return unit(rng) * std::pow(10.0, double(int(rng() % 40) - 20));
    }
}

std::string random_string(std::mt19937_64& rng) {
    static const char* pieces[] = {"a", "Z", "_", " ", "\"", "\\", "/", "\n", "\t", "\x01", "\x1f", "\x7f",
                                   "caf\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\x98\x80", "\xff", "\xc3", "key"};
    std::string s;
    const int n = int(rng() % 6);
    for (int i = 0; i < n; ++i) s += pieces[rng() % (sizeof pieces / sizeof *pieces)];
    return s;
}

json random_value(std::mt19937_64& rng, int depth) {
    const int kinds = depth < 4 ? 9 : 7;
    switch (int(rng() % unsigned(kinds))) {
        case 0: return nullptr;
        case 1: return (rng() & 1) != 0;
        case 2: return int64_t(rng()) >> (rng() % 64);
        case 3: return uint64_t(rng()) >> (rng() % 64);
        case 4:
        case 5: return random_double(rng);
        case 6: return random_string(rng);
        case 7: {
            json a = json::array();
            const int n = int(rng() % 5);
            for (int i = 0; i < n; ++i) a.push_back(random_value(rng, depth + 1));
            return a;
        }
        default: {
            json o = json::object();
            const int n = int(rng() % 5);
            for (int i = 0; i < n; ++i) o[random_string(rng)] = random_value(rng, depth + 1);
            return o;
        }
    }
}

// Writes v through the writer, members in the order the value keeps them.
void write(JsonWriter& w, const json& v) {
    switch (v.type()) {
        case json::value_t::null: w.null(); break;
        case json::value_t::boolean: w.value(v.get<bool>()); break;
        case json::value_t::number_integer: w.value(v.get<int64_t>()); break;
        case json::value_t::number_unsigned: w.value(v.get<uint64_t>()); break;
        case json::value_t::number_float: w.value(v.get<double>()); break;
        case json::value_t::string: w.value(v.get_ref<const std::string&>()); break;
        case json::value_t::array:
            w.begin_array();
            for (const json& e : v) write(w, e);
            w.end_array();
            break;
        case json::value_t::object:
            w.begin_object();
            for (auto it = v.begin(); it != v.end(); ++it) {
                w.key(it.key());
                write(w, it.value());
            }
            w.end_object();
            break;
        default: FAIL() << "unexpected type";
    }
}

std::string written(const json& v, int indent) {
    std::string out;
    JsonWriter w(out, indent);
    write(w, v);
    EXPECT_FALSE(w.complete());  // (not until it is flushed)
    w.flush();
    EXPECT_TRUE(w.complete());
    return out;
}

}  // namespace

TEST(JsonWriter, SameBytesAsDumpOnRandomDocuments) {
    std::mt19937_64 rng(20261221);
    for (int doc = 0; doc < 3000; ++doc) {
        const json v = random_value(rng, 0);
        for (int indent : {0, 1, 2, 4}) {
            const std::string want = v.dump(indent, ' ', false, json::error_handler_t::replace);
            ASSERT_EQ(written(v, indent), want) << "document " << doc << ", indent " << indent;
        }
    }
}

// Handed out in parts, the text is the same when put together again.
TEST(JsonWriter, PartsMakeUpTheSameText) {
    std::mt19937_64 rng(7);
    for (int doc = 0; doc < 300; ++doc) {
        const json v = random_value(rng, 0);
        for (size_t chunk : {size_t(1), size_t(7), size_t(100)}) {
            std::string out, joined;
            size_t parts = 0;
            JsonWriter w(out, 1, [&](std::string_view part) {
                EXPECT_GE(part.size(), chunk);
                joined.append(part);
                ++parts;
            }, chunk);
            write(w, v);
            w.flush();
            EXPECT_LT(out.size(), chunk);  // what is left is less than a part
            joined += out;
            ASSERT_EQ(joined, v.dump(1, ' ', false, json::error_handler_t::replace)) << doc << ", chunk " << chunk;
            if (chunk == 1 && joined.size() > 1) {
                EXPECT_GT(parts, 0u);
            }
        }
    }
}

TEST(JsonWriter, NumbersAsDumpWritesThem) {
    for (double d : {0.0, -0.0, 1.0, -2.0, 0.1, 0.0001, 0.00001, 1e15, 1e16, 123456.7891, 1e300, -1e-300,
                     std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
                     std::nan(""), std::numeric_limits<double>::infinity()}) {
        std::string out;
        JsonWriter w(out, 1);
        w.value(d).flush();
        EXPECT_EQ(out, json(d).dump()) << d;
    }
    std::string out;
    JsonWriter w(out, 1);
    w.begin_array().value(std::numeric_limits<long long>::min()).value(std::numeric_limits<unsigned long long>::max());
    w.value(-1).value(7u).value(true).value("x").null().end_array().flush();
    EXPECT_EQ(out, "[\n -9223372036854775808,\n 18446744073709551615,\n -1,\n 7,\n true,\n \"x\",\n null\n]");
}

// The fast path for numbers of 4 decimals against dump()'s own conversion:
// every k / 10^4 for |k| up to 10^6 (fractions, powers of two, the 0.5 ulp
// edges of small numbers), random ones up to 10^15, and doubles that are
// near such numbers but not them (which it must leave to the other).
TEST(JsonWriter, FourDecimalsAsDumpWritesThem) {
    char fast[64], slow[64];
    size_t taken = 0, tried = 0;
    auto check = [&](double v) {
        ++tried;
        char* end = satinflow::decimal4(fast, v);
        if (!end) return;
        ++taken;
        char* want = nlohmann::detail::to_chars(slow, slow + sizeof slow, v);
        ASSERT_EQ(std::string(fast, end), std::string(slow, want)) << v;
    };
    for (long long k = -1000000; k <= 1000000; ++k) check(double(k) / 1e4);
    std::mt19937_64 rng(4);
    for (int i = 0; i < 300000; ++i) {
        const double k = double(rng() % 1000000000000000ull);
        const double v = k / 1e4 * ((rng() & 1) ? 1 : -1);
        check(v);
        check(std::nextafter(v, 0.0));
        check(std::nextafter(v, HUGE_VAL));
        check(std::round(k / 1e4 * 1e4 / 1e4));  // rounded as the data files round
    }
    EXPECT_EQ(satinflow::decimal4(fast, 0.0), nullptr);
    EXPECT_EQ(satinflow::decimal4(fast, 0.00001), nullptr);
    EXPECT_EQ(satinflow::decimal4(fast, 1e12), nullptr);
    EXPECT_EQ(satinflow::decimal4(fast, 0.12345), nullptr);
    EXPECT_GT(double(taken), 0.45 * double(tried));  // (about half the cases are near misses)
}

// pair(a, b) against the array written value by value: pairs of ints and of
// doubles of every kind (null for the non-finite ones), as array elements
// and as member values, at depths 0 to 8 and 2730, for indents 0, 1, 2 and
// 4 (2730 levels of 4 are some 11 000 spaces a line, where the writer takes
// its general path).
TEST(JsonWriter, PairsAsTheirArrays) {
    std::mt19937_64 rng(9);
    for (const int indent : {0, 1, 2, 4})
        for (const int depth : {0, 1, 2, 3, 4, 5, 6, 7, 8, 2730}) {
            std::string by_pair, by_value;
            JsonWriter p(by_pair, indent), v(by_value, indent);
            for (int d = 0; d < depth; ++d) {
                p.begin_array();
                v.begin_array();
            }
            p.begin_object();
            v.begin_object();
            p.key("a").pair(3, -7);
            v.key("a").begin_array().value(3).value(-7).end_array();
            p.key("b").begin_array();
            v.key("b").begin_array();
            for (int i = 0; i < (depth > 8 ? 20 : 300); ++i) {
                const double x = random_double(rng), y = random_double(rng);
                p.pair(x, y);
                v.begin_array().value(x).value(y).end_array();
                const int m = int32_t(uint32_t(rng())) >> (rng() % 32), n = int(rng() % 100000) - 50000;
                p.pair(m, n);
                v.begin_array().value(m).value(n).end_array();
            }
            p.end_array().end_object();
            v.end_array().end_object();
            for (int d = 0; d < depth; ++d) {
                p.end_array();
                v.end_array();
            }
            p.flush();
            v.flush();
            ASSERT_EQ(by_pair, by_value) << "indent " << indent << ", depth " << depth;
            EXPECT_TRUE(p.complete());
        }
}

TEST(JsonWriter, EmptyContainersStayOnOneLine) {
    std::string out;
    JsonWriter w(out, 2);
    w.begin_object().key("a").begin_array().end_array().key("b").begin_object().end_object().end_object().flush();
    EXPECT_EQ(out, "{\n  \"a\": [],\n  \"b\": {}\n}");
    EXPECT_TRUE(w.complete());
}

TEST(JsonWriter, RefusesMisuse) {
    std::string out;
    {
        JsonWriter w(out, 1);
        w.begin_object().key("b");
        w.value(1);
        EXPECT_THROW(w.key("a"), std::logic_error);  // not after "b"
        EXPECT_THROW(w.key("b"), std::logic_error);  // twice
        EXPECT_THROW(w.value(2), std::logic_error);  // a member without a name
        EXPECT_THROW(w.end_array(), std::logic_error);
        EXPECT_FALSE(w.complete());
        w.key("c").value(3).end_object().flush();
        EXPECT_TRUE(w.complete());
        EXPECT_THROW(w.value(4), std::logic_error);  // a second top value
        EXPECT_THROW(w.end_object(), std::logic_error);
    }
    {
        JsonWriter w(out, 1);
        EXPECT_THROW(w.key("a"), std::logic_error);  // a name outside an object
        w.begin_array();
        EXPECT_THROW(w.key("a"), std::logic_error);
        EXPECT_THROW(w.end_object(), std::logic_error);
        w.begin_object().key("k");
        EXPECT_THROW(w.end_object(), std::logic_error);  // a name without its value
    }
}
