#include "scene/scene_json.h"

#include "error.h"
#include "scene/scene_io.h"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

namespace mv {

using nlohmann::json;

namespace {

// nlohmann reports a byte offset; people want a line and a column.
std::string lineAndColumn(const std::string& text, size_t byte)
{
    size_t line = 1, column = 1;
    for (size_t i = 0; i < text.size() && i + 1 < byte; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Builds the document as nlohmann's DOM parser does, while it tracks the key path of the value being read.
// That lets a number too large for a double be reported at its key, lets a file with far too many balls
// be refused before the rest of it is built, and refuses duplicate keys, which nlohmann would silently
// resolve to the last one.
class TrackingParser {
public:
    using Dom = nlohmann::detail::json_sax_dom_parser<json>;

    // countOnly: check the limits and report errors without building anything (a first pass over large text).
    TrackingParser(json& root, const std::string& text, const std::string& source, bool countOnly = false)
        : dom_(root), text_(text), source_(source), countOnly_(countOnly)
    {
    }

    // NOLINTBEGIN(readability-identifier-naming): the names nlohmann's SAX interface calls
    bool null() { return value() && (countOnly_ || dom_.null()); }
    bool boolean(bool v) { return value() && (countOnly_ || dom_.boolean(v)); }
    bool number_integer(json::number_integer_t v) { return value() && (countOnly_ || dom_.number_integer(v)); }
    bool number_unsigned(json::number_unsigned_t v) { return value() && (countOnly_ || dom_.number_unsigned(v)); }
    bool number_float(json::number_float_t v, const json::string_t& s)
    {
        return value() && (countOnly_ || dom_.number_float(v, s));
    }
    bool string(json::string_t& v) { return value() && (countOnly_ || dom_.string(v)); }
    bool binary(json::binary_t& v) { return value() && (countOnly_ || dom_.binary(v)); }

    bool start_object(size_t n)
    {
        value();
        push(false);
        return countOnly_ || dom_.start_object(n);
    }

    bool key(json::string_t& k)
    {
        Frame& f = frames_.back();
        if (!f.keys.insert(k).second) {
            f.key = k;
            fail(path(), "duplicate key");
        }
        f.key = k;
        return countOnly_ || dom_.key(k);
    }

    bool end_object()
    {
        frames_.pop_back();
        return countOnly_ || dom_.end_object();
    }

    bool start_array(size_t n)
    {
        value();
        push(true);
        return countOnly_ || dom_.start_array(n);
    }

    bool end_array()
    {
        frames_.pop_back();
        return countOnly_ || dom_.end_array();
    }

    template <class Exception>
    bool parse_error(size_t byte, const std::string& token, const Exception& e)
    {
        if (e.id == 406) // the lexer read a number that overflows a double: 1e999
            fail(path(true), "the number " + token + " is out of range (JSON numbers must be finite)");
        std::string what = e.what();
        // Drop nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix.
        const auto colon = what.find(": ");
        std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
        const char bad = byte >= 1 && byte <= text_.size() ? text_[byte - 1] : 0;
        if (bad == 'N' || bad == 'I' || bad == 'n' || bad == 'i')
            reason += " (JSON has no NaN or Infinity)";
        throw InputError(source_ + ": " + lineAndColumn(text_, byte) + ": malformed JSON: " + reason);
    }
    // NOLINTEND(readability-identifier-naming)

private:
    struct Frame {
        bool array = false;
        size_t index = 0; // arrays: index of the next element
        std::string key;  // objects: the last key read
        std::set<std::string> keys;
    };

    // Scene files nest six levels deep; far deeper input is not a scene, and deep trees cost stack elsewhere.
    static constexpr size_t kMaxNesting = 64;

    [[noreturn]] void fail(const std::string& at, const std::string& reason) const
    {
        throw InputError(source_ + ": " + (at.empty() ? std::string("(top level)") : at) + ": " + reason);
    }

    // A value starts: inside an array it takes the next index.
    bool value()
    {
        if (frames_.empty() || !frames_.back().array)
            return true;
        Frame& f = frames_.back();
        ++f.index;
        if (frames_.size() == 2 && !frames_[0].array && frames_[0].key == "balls" && f.index > kMaxBalls)
            fail("balls", "holds more than " + std::to_string(kMaxBalls) + " balls, the most a scene may have");
        return true;
    }

    void push(bool array)
    {
        if (frames_.size() >= kMaxNesting)
            fail(path(), "nested more than " + std::to_string(kMaxNesting) + " levels deep");
        frames_.push_back(Frame{array, 0, {}, {}});
    }

    // pending: the innermost array's next element has begun but not been counted (a number being lexed).
    std::string path(bool pending = false) const
    {
        std::string p;
        for (size_t d = 0; d < frames_.size(); ++d) {
            const Frame& f = frames_[d];
            if (f.array) {
                const size_t n = f.index + (pending && d + 1 == frames_.size() ? 1 : 0);
                if (n > 0) {
                    p += '[';
                    p += std::to_string(n - 1);
                    p += ']';
                }
            } else if (!f.key.empty() || !f.keys.empty()) {
                if (!p.empty())
                    p += '.';
                p += f.key;
            }
        }
        return p;
    }

    Dom dom_;
    const std::string& text_;
    const std::string& source_;
    bool countOnly_ = false;
    std::vector<Frame> frames_;
};

} // namespace

json parseJson(const std::string& text, const std::string& source)
{
    json doc;
    // Large text is read once without building anything, so that a file past a limit (a million balls and
    // one) is refused before its document takes memory; small text is not worth the second pass.
    constexpr size_t kCheckFirstBytes = 8u << 20;
    if (text.size() > kCheckFirstBytes) {
        json unused;
        TrackingParser check(unused, text, source, true);
        json::sax_parse(text, &check, json::input_format_t::json, true, false);
    }
    TrackingParser parser(doc, text, source);
    json::sax_parse(text, &parser, json::input_format_t::json, true, false);
    return doc;
}

} // namespace mv
