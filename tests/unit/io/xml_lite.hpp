// A strict little XML reader for the tests of generated XML (the XDMF sidecar): elements,
// attributes, text, comments, the XML declaration and a DOCTYPE without an internal subset.
// Anything not well formed throws std::runtime_error with the offset: an unclosed or mismatched
// tag, a duplicate or unquoted attribute, a raw '<' or an unknown entity in text or attribute
// values, content outside the one root element.
#pragma once

#include <cctype>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs::test::xml {

struct Element {
    std::string name;
    std::map<std::string, std::string> attrs;
    std::vector<std::unique_ptr<Element>> children;
    std::string text; // the concatenated character data directly inside this element

    std::string attr(const std::string& k) const {
        const auto it = attrs.find(k);
        return it == attrs.end() ? std::string() : it->second;
    }
    /// Every descendant (depth first, this element included) called name.
    void find_all(const std::string& n, std::vector<const Element*>& out) const {
        if (name == n) out.push_back(this);
        for (const auto& c : children)
            c->find_all(n, out);
    }
    std::vector<const Element*> all(const std::string& n) const {
        std::vector<const Element*> out;
        find_all(n, out);
        return out;
    }
    std::vector<const Element*> kids(const std::string& n) const {
        std::vector<const Element*> out;
        for (const auto& c : children)
            if (c->name == n) out.push_back(c.get());
        return out;
    }
};

class Parser {
  public:
    explicit Parser(std::string s)
        : s_(std::move(s)) {}

    std::unique_ptr<Element> document() {
        if (s_.compare(0, 5, "<?xml") == 0) {
            const std::size_t e = s_.find("?>");
            if (e == std::string::npos) fail("unterminated XML declaration");
            i_ = e + 2;
        }
        std::unique_ptr<Element> root;
        for (;;) {
            skip_space();
            if (i_ >= s_.size()) break;
            if (starts("<!--")) {
                comment();
            } else if (starts("<!DOCTYPE")) {
                if (root) fail("DOCTYPE after the root element");
                const std::size_t e = s_.find('>', i_);
                if (e == std::string::npos) fail("unterminated DOCTYPE");
                if (s_.substr(i_, e - i_).find('[') != std::string::npos &&
                    s_.substr(i_, e - i_).find(']') == std::string::npos)
                    fail("DOCTYPE internal subset not supported");
                i_ = e + 1;
            } else if (starts("<")) {
                if (root) fail("a second root element");
                root = element();
            } else {
                fail("character data outside the root element");
            }
        }
        if (!root) fail("no root element");
        return root;
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error("XML not well formed at offset " + std::to_string(i_) + ": " +
                                 what);
    }
    bool starts(const char* p) const {
        return s_.compare(i_, std::char_traits<char>::length(p), p) == 0;
    }
    void skip_space() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])))
            ++i_;
    }
    void comment() {
        const std::size_t e = s_.find("-->", i_ + 4);
        if (e == std::string::npos) fail("unterminated comment");
        if (s_.substr(i_ + 4, e - i_ - 4).find("--") != std::string::npos)
            fail("'--' inside a comment");
        i_ = e + 3;
    }
    static bool name_char(char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
               c == ':';
    }
    std::string name() {
        const std::size_t b = i_;
        if (i_ >= s_.size() ||
            !(std::isalpha(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == ':'))
            fail("expected a name");
        while (i_ < s_.size() && name_char(s_[i_]))
            ++i_;
        return s_.substr(b, i_ - b);
    }
    /// Decodes the five predefined entities and numeric references; a raw '<' or a stray '&'
    /// is an error.
    std::string decoded(const std::string& raw) const {
        std::string o;
        for (std::size_t k = 0; k < raw.size(); ++k) {
            if (raw[k] == '<') fail("raw '<' in character data or an attribute value");
            if (raw[k] != '&') {
                o += raw[k];
                continue;
            }
            const std::size_t e = raw.find(';', k);
            if (e == std::string::npos) fail("'&' without ';'");
            const std::string ent = raw.substr(k + 1, e - k - 1);
            if (ent == "amp")
                o += '&';
            else if (ent == "lt")
                o += '<';
            else if (ent == "gt")
                o += '>';
            else if (ent == "quot")
                o += '"';
            else if (ent == "apos")
                o += '\'';
            else if (!ent.empty() && ent[0] == '#')
                o += '?';
            else
                fail("unknown entity '&" + ent + ";'");
            k = e;
        }
        return o;
    }
    std::unique_ptr<Element> element() {
        ++i_; // '<'
        auto el = std::make_unique<Element>();
        el->name = name();
        for (;;) {
            skip_space();
            if (i_ >= s_.size()) fail("unterminated start tag <" + el->name + ">");
            if (starts("/>")) {
                i_ += 2;
                return el;
            }
            if (s_[i_] == '>') {
                ++i_;
                break;
            }
            const std::string k = name();
            skip_space();
            if (i_ >= s_.size() || s_[i_] != '=') fail("attribute '" + k + "' without '='");
            ++i_;
            skip_space();
            if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\''))
                fail("attribute '" + k + "' not quoted");
            const char q = s_[i_++];
            const std::size_t e = s_.find(q, i_);
            if (e == std::string::npos) fail("unterminated attribute '" + k + "'");
            if (el->attrs.count(k)) fail("duplicate attribute '" + k + "'");
            el->attrs[k] = decoded(s_.substr(i_, e - i_));
            i_ = e + 1;
        }
        for (;;) {
            const std::size_t lt = s_.find('<', i_);
            if (lt == std::string::npos) fail("unclosed element <" + el->name + ">");
            el->text += decoded(s_.substr(i_, lt - i_));
            i_ = lt;
            if (starts("<!--")) {
                comment();
            } else if (starts("</")) {
                i_ += 2;
                const std::string n = name();
                if (n != el->name) fail("</" + n + "> closes <" + el->name + ">");
                skip_space();
                if (i_ >= s_.size() || s_[i_] != '>') fail("bad end tag </" + n);
                ++i_;
                return el;
            } else {
                el->children.push_back(element());
            }
        }
    }

    std::string s_;
    std::size_t i_ = 0;
};

inline std::unique_ptr<Element> parse(const std::string& text) {
    return Parser(text).document();
}

} // namespace gs::test::xml
